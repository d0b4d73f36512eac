# The fuzzers' entry points, shared by the libFuzzer targets and the replay
# test (docs/testing.md).
add_library(texsketch_fuzz_entries STATIC FuzzEntryPoints.h FuzzEntryPoints.cpp)
target_link_libraries(texsketch_fuzz_entries PUBLIC texsketch_document PRIVATE texsketch_warnings)

# The seed corpus and every input a fuzzer ever crashed on, through the same
# entry points, in every build (no sanitizer needed).
texsketch_add_test(texsketch_fuzz_replay_tests SOURCES FuzzReplayTest.cpp LIBS texsketch_fuzz_entries)
target_compile_definitions(texsketch_fuzz_replay_tests PRIVATE
    TEXSKETCH_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# The libFuzzer targets: clang, -DTEXSKETCH_BUILD_FUZZERS=ON. The code they
# reach is built with -fsanitize=fuzzer-no-link (top-level CMakeLists.txt).
if(TEXSKETCH_BUILD_FUZZERS)
    foreach(fuzzer texsketch_fuzz_project texsketch_fuzz_image)
        if(fuzzer STREQUAL texsketch_fuzz_project)
            add_executable(${fuzzer} ProjectLoaderFuzzer.cpp)
        else()
            add_executable(${fuzzer} ImageReaderFuzzer.cpp)
        endif()
        target_link_libraries(${fuzzer} PRIVATE texsketch_fuzz_entries texsketch_warnings)
        target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
    endforeach()
endif()
