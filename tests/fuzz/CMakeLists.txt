# Fuzz.Config: the config loader's fuzzer, built with clang++ in its own build folder and run for
# ARMSWING_FUZZ_SECONDS (skipped when clang++ or libFuzzer is missing).
set(ARMSWING_FUZZ_SECONDS 60 CACHE STRING "seconds Fuzz.Config fuzzes the config loader")
add_test(NAME Fuzz.Config
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/config_fuzz_test.sh"
                 "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/fuzz" "${ARMSWING_FUZZ_SECONDS}")
set_tests_properties(Fuzz.Config PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS fuzz)
