#include "afford_dataset/body_units.hpp"

#include "flag_file.hpp"

namespace afford::dataset {

namespace {
constexpr detail::FlagFile kRecord{kBodyUnitsFile, "afford-body-units 1", "canonical_body"};
}  // namespace

void write_body_units(const std::filesystem::path& folder, bool canonical_body) {
  detail::write_flag_file(folder, kRecord, canonical_body);
}

std::optional<bool> read_body_units(const std::filesystem::path& features) {
  return detail::read_flag_file(features, kRecord);
}

std::string body_units_meaning(std::optional<bool> canonical_body) {
  if (!canonical_body) return "no body units recorded";
  return *canonical_body ? "positions on the body in units of the person's size, motion in units of their pace"
                         : "millimetres and frames as recorded";
}

}  // namespace afford::dataset
