# The libFuzzer target (Clang only; the fuzz preset adds the sanitizers to
# every target, the core included). `make fuzz` builds and runs it.
add_executable(fuzz_inputs fuzz_inputs.cpp)
target_link_libraries(fuzz_inputs PRIVATE ascent::core)
target_link_options(fuzz_inputs PRIVATE -fsanitize=fuzzer)
