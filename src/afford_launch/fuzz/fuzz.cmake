# afford_launch's harness (tools/fuzz/CMakeLists.txt): launch files. launch_file.cpp parses only
# (no processes, no DDS); it uses afford_runtime's parameter values.
afford_fuzz_library(afford_launch SOURCES src/launch_file.cpp LIBRARIES fuzz_afford_runtime)
afford_fuzz_harness(fuzz_launch_yaml LIBRARIES fuzz_afford_launch DICT fuzz/fuzz_launch_yaml.dict)
