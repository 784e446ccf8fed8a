# afford_files in the fuzz build (tools/fuzz/CMakeLists.txt): no harness of its own (it parses
# nothing), only the library the other packages' writers link (atomic writes).
afford_fuzz_library(afford_files SOURCES src/atomic_write.cpp)
