// Name -> index lookups of the label maps (labels.hpp). Besides the classmap/affmap names they
// accept the paper's names for the same classes (scrubbing, scrubbable, scrubber), so labels
// written by either convention read the same.
#include "afford_dataset/labels.hpp"

#include <algorithm>

namespace afford::dataset {
namespace {

template <std::size_t N>
std::optional<int> index_in(const std::array<std::string_view, N>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
}

}  // namespace

std::optional<int> sub_activity_index(std::string_view name) {
  if (name == "scrubbing") name = "cleaning";
  return index_in(kSubActivityNames, name);
}

std::optional<int> affordance_index(std::string_view name) {
  if (name == "scrubbable") name = "cleanable";
  if (name == "scrubber") name = "cleaner";
  return index_in(kAffordanceNames, name);
}

std::optional<int> activity_index(std::string_view name) {
  if (auto i = index_in(kActivityNames, name)) return i;
  return index_in(kActivityShortNames, name);
}

}  // namespace afford::dataset
