# afford_introspection's harness (tools/fuzz/CMakeLists.txt): the CLI's IDL-driven codec
# (idl_codec.cpp), YAML to CDR and CDR to YAML, over the IDL files of interfaces/.
afford_fuzz_library(afford_introspection SOURCES src/idl_codec.cpp LIBRARIES yaml-cpp)
afford_fuzz_harness(fuzz_idl_codec LIBRARIES fuzz_afford_introspection DICT fuzz/fuzz_idl_codec.dict)
target_include_directories(fuzz_idl_codec PRIVATE "${AFFORD_ROOT}/src/afford_introspection/src")
target_compile_definitions(fuzz_idl_codec PRIVATE AFFORD_INTERFACES_DIR="${AFFORD_ROOT}/interfaces")
