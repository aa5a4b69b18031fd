find_package(GTest REQUIRED)
include(GoogleTest)

# Where the published reference data and the oracle live (tests skip cleanly without them).
set(ASCENT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "the shared/ folder with data/ and oracle/")
set(ASCENT_FIXTURES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
set(ASCENT_TEST_SUPPORT_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

function(ascent_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ascent::core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${ASCENT_TEST_SUPPORT_DIR})
  target_compile_definitions(${name} PRIVATE
    ASCENT_SHARED_DIR="${ASCENT_SHARED_DIR}" ASCENT_FIXTURES_DIR="${ASCENT_FIXTURES_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ascent_add_test(atmosphere_test core/atmosphere_test.cpp)
ascent_add_test(natural_shape_test core/natural_shape_test.cpp)
ascent_add_test(bubble_shape_test core/bubble_shape_test.cpp)
ascent_add_test(envelope_test core/envelope_test.cpp)
ascent_add_test(sun_test core/sun_test.cpp)
ascent_add_test(heat_transfer_test core/heat_transfer_test.cpp)
ascent_add_test(drag_test core/drag_test.cpp)
ascent_add_test(venting_test core/venting_test.cpp)
ascent_add_test(integrator_test core/integrator_test.cpp)
ascent_add_test(deck_io_test core/deck_io_test.cpp)
ascent_add_test(scenario_json_test core/scenario_json_test.cpp)
ascent_add_test(error_test core/error_test.cpp)
ascent_add_test(flight_events_test core/flight_events_test.cpp)

# The README's worked example of an effect ("Adding a physical effect"),
# compiled from its code block as a reader would copy it.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/README.md")
file(READ "${PROJECT_SOURCE_DIR}/README.md" ascent_readme)
string(REGEX MATCH "```cpp\n(// core/src/effects/film_ice\\.cpp\n[^`]*)```" ascent_readme_example "${ascent_readme}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "README.md has no code block that starts '// core/src/effects/film_ice.cpp' "
                      "(section 'Adding a physical effect'): tests/core/effect_example_test.cpp compiles it")
endif()
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/readme_example/film_ice.cpp" CONTENT "${CMAKE_MATCH_1}" @ONLY)
ascent_add_test(effect_example_test core/effect_example_test.cpp
                "${CMAKE_CURRENT_BINARY_DIR}/readme_example/film_ice.cpp")

add_subdirectory(acceptance)
