add_library(ascent_core
  src/error.cpp
  src/text_file.cpp
  src/atmosphere.cpp
  src/natural_shape.cpp
  src/bubble_shape.cpp
  src/envelope.cpp
  src/sun.cpp
  src/heat_transfer.cpp
  src/drag.cpp
  src/venting.cpp
  src/scenario.cpp
  src/dynamics.cpp
  src/trajectory.cpp
  src/flight_events.cpp
  src/simulation.cpp
  src/deck_io.cpp
  src/scenario_json.cpp
  src/result_json.cpp
  src/flight_data.cpp
  src/compare.cpp
  src/drag_inversion.cpp
  src/fitting.cpp
  src/drag_regression.cpp
  src/diagnosis.cpp
  src/effects/registry.cpp
  src/effects/drag_scale.cpp
  src/effects/drag_froude.cpp
  src/effects/drag_reynolds.cpp
  src/effects/drag_fractional_volume.cpp
  src/effects/added_mass.cpp
  src/effects/gas_ir.cpp
  src/effects/solar_absorption.cpp
  src/effects/albedo.cpp
  src/effects/film_ir.cpp
  src/effects/film_ir_absorption.cpp
  src/effects/film_ir_emission.cpp
  src/effects/convection_gas_film.cpp
  src/effects/convection_film_air.cpp
  src/effects/film_mass.cpp
  src/effects/free_lift.cpp
  src/effects/payload_mass.cpp
  src/effects/balloon_mass.cpp
  src/effects/launch_pressure.cpp
  src/effects/air_temperature.cpp
  src/effects/tropopause.cpp
  src/effects/ballast_drop.cpp
  src/effects/gas_leak.cpp
  src/effects/vertical_air_motion.cpp
  src/effects/venting_energy.cpp
  src/effects/reflected_solar_at_night.cpp
)
add_library(ascent::core ALIAS ascent_core)
target_include_directories(ascent_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ascent_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(ascent_core PUBLIC cxx_std_17)
# The diagnosis fits its single effects on every core, natively; in
# WebAssembly the page runs it in one Web Worker, without threads.
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
  target_link_libraries(ascent_core PUBLIC Threads::Threads)
  target_compile_definitions(ascent_core PRIVATE ASCENT_THREADS=1)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(ascent_core PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()
if(EMSCRIPTEN)
  # Link-time optimisation inlines the atmosphere, shape and heat terms into
  # the right-hand side across files: 5 % off the default flight in WASM
  # (README, Benchmarks). Native builds go without: there it gains 4 % of the
  # instructions and costs every test executable a slower link.
  target_compile_options(ascent_core PUBLIC -fwasm-exceptions -msimd128 -flto)
  target_link_options(ascent_core PUBLIC -fwasm-exceptions -flto)
endif()

if(ASCENT_BUILD_CLI AND NOT EMSCRIPTEN)
  add_executable(ascent cli/main.cpp)
  target_link_libraries(ascent PRIVATE ascent::core)
  # Linked statically where the toolchain can (not under the sanitizers):
  # the dynamic loader's relocations of libstdc++ were a third of the
  # tool's 3 ms start, and the whole run of the oracle's case a took 22.5
  # against 18.6 ms of wall clock (README, Benchmarks).
  option(ASCENT_STATIC_CLI "Link the ascent command-line tool statically" ON)
  if(ASCENT_STATIC_CLI AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
    include(CheckLinkerFlag)
    check_linker_flag(CXX -static ASCENT_LINKER_HAS_STATIC)
    if(ASCENT_LINKER_HAS_STATIC)
      target_link_options(ascent PRIVATE -static)
    endif()
  endif()
endif()
