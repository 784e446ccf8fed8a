# afford_bag's harnesses (tools/fuzz/CMakeLists.txt): an MCAP storage file, a sqlite3 storage
# file, metadata.yaml. Each storage file is opened by content and read to the end.
pkg_check_modules(FUZZ_BAG_CODECS REQUIRED IMPORTED_TARGET libzstd liblz4 sqlite3 zlib)
afford_fuzz_library(afford_bag
  SOURCES src/compression.cpp src/metadata.cpp src/mcap_reader.cpp src/mcap_writer.cpp
          src/sqlite_reader.cpp src/sqlite_writer.cpp src/storage_reader.cpp src/bag_reader.cpp
          src/bag_writer.cpp src/info.cpp src/qos_profiles.cpp
  LIBRARIES PkgConfig::FUZZ_BAG_CODECS yaml-cpp fuzz_afford_files)
afford_fuzz_harness(fuzz_bag_mcap SOURCE fuzz/fuzz_bag_storage.cpp LIBRARIES fuzz_afford_bag
  DICT fuzz/fuzz_bag_mcap.dict)
target_compile_definitions(fuzz_bag_mcap PRIVATE AFFORD_FUZZ_STORAGE_FILE="bag_0.mcap")
afford_fuzz_harness(fuzz_bag_sqlite SOURCE fuzz/fuzz_bag_storage.cpp LIBRARIES fuzz_afford_bag
  DICT fuzz/fuzz_bag_sqlite.dict)
target_compile_definitions(fuzz_bag_sqlite PRIVATE AFFORD_FUZZ_STORAGE_FILE="bag_0.db3")
afford_fuzz_harness(fuzz_bag_metadata LIBRARIES fuzz_afford_bag DICT fuzz/fuzz_bag_metadata.dict)
