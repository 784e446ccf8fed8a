// The dataset's label files (label_files.hpp): activityLabel.txt and labeling.txt of one
// activity folder, split at kPartSeparator, read as read_label_folder does.
#include "afford_dataset/label_files.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fz = afford::fuzz;
  fz::clear_scratch();
  const auto parts = fz::split(std::string_view(reinterpret_cast<const char*>(data), size), fz::kPartSeparator);
  const auto activity = fz::write_file("folder/activityLabel.txt", parts[0]);
  const auto labeling = fz::write_file("folder/labeling.txt", parts.size() > 1 ? parts[1] : "");
  try {
    afford::dataset::LabelSet labels;
    afford::dataset::read_label_folder(activity.parent_path(), labels);
  } catch (const std::exception& e) {
    fz::require_named(e, "folder/");
  }
  return 0;
}
