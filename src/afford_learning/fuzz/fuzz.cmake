# afford_learning's harnesses (tools/fuzz/CMakeLists.txt): model files and the model folder's
# manifest. The model's checks need afford_mrf's feature map (its dimension) and afford_dataset's
# label maps.
afford_fuzz_library(afford_mrf
  SOURCES ../afford_mrf/src/sparse_vector.cpp ../afford_mrf/src/model_options.cpp
          ../afford_mrf/src/labeling.cpp ../afford_mrf/src/graph.cpp
          ../afford_mrf/src/feature_map.cpp ../afford_mrf/src/loss.cpp
          ../afford_mrf/src/potentials.cpp
  LIBRARIES fuzz_afford_dataset Eigen3::Eigen)
afford_fuzz_library(afford_learning
  SOURCES src/model_file.cpp src/model_folder.cpp src/activity_classifier.cpp
          src/training_options.cpp src/multiclass.cpp src/cutting_plane.cpp
          src/working_set_qp.cpp src/parallel.cpp
  LIBRARIES fuzz_afford_mrf Threads::Threads)
afford_fuzz_harness(fuzz_model_file LIBRARIES fuzz_afford_learning DICT fuzz/fuzz_model_file.dict)
afford_fuzz_harness(fuzz_model_folder LIBRARIES fuzz_afford_learning DICT fuzz/fuzz_model_file.dict)
