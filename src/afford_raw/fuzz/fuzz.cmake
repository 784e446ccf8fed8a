# afford_raw's harness (tools/fuzz/CMakeLists.txt): the recording tree's text files. The RGB-D
# PNG images are left out: their decoder is OpenCV's (libpng), not ours.
afford_fuzz_library(afford_raw
  SOURCES src/parse_error.cpp src/text_fields.cpp src/skeleton.cpp src/object_track.cpp
          src/label_files.cpp src/global_transform.cpp src/segmentation_files.cpp
          src/object_centroids.cpp src/recording_folders.cpp
  LIBRARIES Eigen3::Eigen fuzz_afford_files)
afford_fuzz_harness(fuzz_raw_text LIBRARIES fuzz_afford_raw DICT fuzz/fuzz_raw_text.dict)
