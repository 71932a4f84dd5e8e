# SPDX-License-Identifier: MIT
# Modules form a DAG: core <- maps, analysis (concepts only) <- pipeline; core <- dem.
add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(analysis)
add_subdirectory(pipeline)
add_subdirectory(dem)
add_subdirectory(hamiltonian)
add_subdirectory(bsr)
add_subdirectory(flows)
