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

add_subdirectory(acceptance)
