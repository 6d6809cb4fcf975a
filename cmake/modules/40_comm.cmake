# Team message transport: LCM types generated at build time from lcmtypes/dtpp/*.lcm (never
# committed), the dtpp_comm library (TeamTransport, LcmTransport, MemoryTransport), its tests and
# the LCM latency benchmark. Debian's liblcm-dev (1.3.1) has no CMake config and no
# lcm_wrap_types, so LCM is found with pkg-config and lcm-gen is run by a custom command.

pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
# Team message authentication (keyed BLAKE2b, crypto_generichash; issue 13): Debian libsodium-dev.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_program(DTPP_LCM_GEN lcm-gen REQUIRED)

# One struct per file, the file named after the struct: lcm-gen writes dtpp_lcm/<struct>.hpp.
file(GLOB DTPP_LCM_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lcmtypes/dtpp/*.lcm)
list(SORT DTPP_LCM_FILES)
set(DTPP_LCM_GEN_DIR ${CMAKE_BINARY_DIR}/dtpp_lcmtypes)
set(DTPP_LCM_HEADERS)
foreach(lcm_file ${DTPP_LCM_FILES})
  get_filename_component(lcm_struct ${lcm_file} NAME_WE)
  list(APPEND DTPP_LCM_HEADERS ${DTPP_LCM_GEN_DIR}/dtpp_lcm/${lcm_struct}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${DTPP_LCM_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DTPP_LCM_GEN_DIR}
  COMMAND ${DTPP_LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${DTPP_LCM_GEN_DIR} ${DTPP_LCM_FILES}
  DEPENDS ${DTPP_LCM_FILES}
  COMMENT "lcm-gen: C++ headers for lcmtypes/dtpp"
  VERBATIM)
add_custom_target(dtpp_lcmtypes_gen DEPENDS ${DTPP_LCM_HEADERS})

dtpp_library(NAME dtpp_comm DIR src/comm DEPS PkgConfig::LCM PkgConfig::SODIUM)
target_sources(dtpp_comm PRIVATE ${DTPP_LCM_HEADERS})
add_dependencies(dtpp_comm dtpp_lcmtypes_gen)
# SYSTEM: the generated code is not -Wpedantic clean (void* vs function pointer comparison).
target_include_directories(dtpp_comm SYSTEM PUBLIC ${DTPP_LCM_GEN_DIR})

# Unit tests run anywhere (memq:// and MemoryTransport); lcm_udp_test skips itself unless run
# through launch_scripts/netns_run.sh.
dtpp_gtests(DIR test/comm LIBS dtpp_comm TIMEOUT 120)
dtpp_bench(NAME bench_comm SOURCE bench/comm_bench.cpp LIBS dtpp_comm CLI11::CLI11)
