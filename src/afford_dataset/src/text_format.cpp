#include "afford_dataset/text_format.hpp"
#include "afford_dataset/error.hpp"
namespace afford::dataset {
Dataset read_text_format(const std::filesystem::path& p) { throw Error(p.string(), "", "text format reader not built yet"); }
}
