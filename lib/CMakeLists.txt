# SPDX-License-Identifier: MIT
# Modules form a DAG: core <- maps <- analysis <- pipeline.
add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(analysis)
add_subdirectory(pipeline)
add_subdirectory(hamiltonian)
