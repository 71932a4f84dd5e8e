# SPDX-License-Identifier: MIT
# Modules form a DAG (docs/design.md): core <- maps, flows, dem, bsr, hamiltonian;
# analysis sees only core's concepts; flows uses analysis's QR Lyapunov loop (qr_spectrum.hpp); app (the application layer: run by name, write, plot)
# may use all of them and nothing depends on it but tools/. bihamiltonian uses core and hamiltonian;
# no other physics module uses another (bsr takes its floor motion from core, not from dem).
# Each lib/<module>/CMakeLists.txt is one tapdyn_add_module() call (cmake/TapdynModule.cmake):
# target tapdyn::<module>, installed and exported.
add_subdirectory(core)
add_subdirectory(maps)
add_subdirectory(analysis)
add_subdirectory(flows)
add_subdirectory(dem)
add_subdirectory(hamiltonian)
add_subdirectory(bsr)
add_subdirectory(bihamiltonian)
add_subdirectory(usersys)
add_subdirectory(app)
