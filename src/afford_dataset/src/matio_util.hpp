// Small RAII and conversion helpers around libmatio, shared by the .mat reader and writer.
// Internal to the library.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <matio.h>

namespace afford::dataset::detail {

struct MatCloser { void operator()(mat_t* m) const { if (m) Mat_Close(m); } };
struct VarFreer { void operator()(matvar_t* v) const { if (v) Mat_VarFree(v); } };
using MatPtr = std::unique_ptr<mat_t, MatCloser>;
using VarPtr = std::unique_ptr<matvar_t, VarFreer>;

// Routes libmatio's messages into a buffer instead of stderr (once per process); the last one
// is added to our errors, so the user sees why libmatio gave up.
void quiet_matio();
std::string last_matio_message();

std::size_t numel(const matvar_t* v);
bool is_numeric(const matvar_t* v);
// The values of a real numeric array as doubles (column-major); false when `v` is not one.
bool numbers(const matvar_t* v, std::vector<double>& out);
// The text of a char array; false when `v` is not one.
bool text(const matvar_t* v, std::string& out);

}  // namespace afford::dataset::detail
