// A model folder's manifest (model_folder.hpp): the bytes as manifest.txt beside a fixed, valid
// model.txt (model_seed.hpp's model, so the seeds' recorded size and checksum match it), read by
// load_model_folder. The model file itself is fuzz_model_file's.
#include "afford_learning/model/model_file.hpp"
#include "afford_learning/model/model_folder.hpp"
#include "fuzz_support.hpp"
#include "model_seed.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto folder = afford::fuzz::scratch_dir() / "folder";
  std::filesystem::create_directories(folder);
  afford::learning::save_model(afford::fuzz::seed_model(), folder / afford::learning::kModelFile);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto manifest = afford::fuzz::write_file(
      std::filesystem::path("folder") / afford::learning::kManifestFile,
      std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    afford::learning::load_model_folder(manifest.parent_path());
  } catch (const std::exception& e) {
    afford::fuzz::require_named(e, "folder");
  }
  return 0;
}
