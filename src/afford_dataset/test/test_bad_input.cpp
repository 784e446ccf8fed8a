// Bad input, made at test time from the real files (damaged copies in a temp dir): each gives
// dataset::Error naming the file, the video (where one is concerned) and the problem.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <matio.h>
#include <zlib.h>

#include <afford_test_support/cad120.hpp>

#include "afford_dataset/error.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/text_format.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace ad = afford::dataset;
namespace fs = std::filesystem;

namespace {

constexpr const char* kMat = "features/groundtruth/CAD120.mat";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

// Runs read_mat on `file`, expects an Error and returns it.
ad::Error read_error(const fs::path& file) {
  try {
    ad::read_mat(file);
  } catch (const ad::Error& e) {
    EXPECT_EQ(e.file(), file.string()) << e.what();
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a dataset::Error: " << e.what();
    return ad::Error("", "", "");
  }
  ADD_FAILURE() << "no error for " << file;
  return ad::Error("", "", "");
}

bool has(const ad::Error& e, const std::string& text) {
  return std::string(e.what()).find(text) != std::string::npos;
}

// The top-level elements of a MAT v5 file: (variable name, the element's bytes with its tag).
std::vector<std::pair<std::string, std::string>> elements(const std::string& bytes) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t pos = 128;
  while (pos + 8 <= bytes.size()) {
    std::uint32_t tag[2];
    std::memcpy(tag, bytes.data() + pos, 8);
    const std::size_t len = 8 + (tag[0] == 15 ? tag[1] : (tag[1] + 7) / 8 * 8);
    std::string head(256, '\0');
    if (tag[0] == 15) {  // compressed: the name is in the first inflated bytes
      z_stream z{};
      inflateInit(&z);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + pos + 8));
      z.avail_in = tag[1];
      z.next_out = reinterpret_cast<Bytef*>(head.data());
      z.avail_out = 256;
      inflate(&z, Z_SYNC_FLUSH);
      inflateEnd(&z);
    } else {
      head = bytes.substr(pos, 256);
    }
    // miMATRIX tag (8), array flags (16), dims tag + data, then the name element.
    std::uint32_t dims_bytes, name_tag, name_len;
    std::memcpy(&dims_bytes, head.data() + 28, 4);
    const std::size_t name_at = 32 + (dims_bytes + 7) / 8 * 8;
    std::memcpy(&name_tag, head.data() + name_at, 4);
    std::memcpy(&name_len, head.data() + name_at + 4, 4);
    const std::string name = (name_tag >> 16) ? head.substr(name_at + 4, name_tag >> 16)
                                              : head.substr(name_at + 8, name_len);
    out.emplace_back(name, bytes.substr(pos, len));
    pos += len;
  }
  return out;
}

// Copies a .mat, passing the variables `names` through libmatio: `edit` may change one in place
// or return false to leave it out. The other variables are copied byte for byte (fast: the bulk
// X and Xt stay untouched unless named).
void rewrite(const fs::path& src, const fs::path& dst, const std::vector<std::string>& names,
             const std::function<bool(matvar_t*)>& edit,
             matio_compression compression = MAT_COMPRESSION_ZLIB) {
  const std::string bytes = slurp(src);
  std::string out = bytes.substr(0, 128);
  mat_t* in = Mat_Open(src.string().c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(in, nullptr);
  for (const auto& [name, raw] : elements(bytes)) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      out += raw;
      continue;
    }
    matvar_t* v = Mat_VarRead(in, name.c_str());
    ASSERT_NE(v, nullptr) << name;
    if (edit(v)) {
      const fs::path one = dst.string() + ".one";
      mat_t* w = Mat_CreateVer(one.string().c_str(), nullptr, MAT_FT_MAT5);
      Mat_VarWrite(w, v, compression);
      Mat_Close(w);
      out += slurp(one).substr(128);
      fs::remove(one);
    }
    Mat_VarFree(v);
  }
  Mat_Close(in);
  spit(dst, out);
}

double* cell_data(matvar_t* v, int i) { return static_cast<double*>(Mat_VarGetCell(v, i)->data); }

std::string id_of_cell(const fs::path& mat, int i) {
  return ad::read_mat(mat).videos.at(static_cast<std::size_t>(i)).id;
}

}  // namespace

TEST(BadMat, TruncatedFile) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  afford::testing::TempDir dir;
  const std::string bytes = slurp(mat);
  for (const std::size_t keep : {std::size_t{0}, std::size_t{100}, std::size_t{200}, bytes.size() / 2, bytes.size() - 1}) {
    SCOPED_TRACE(keep);
    const fs::path cut = dir / ("cut_" + std::to_string(keep) + ".mat");
    spit(cut, bytes.substr(0, keep));
    const ad::Error e = read_error(cut);
    EXPECT_TRUE(has(e, "truncated") || has(e, "not a MATLAB v5 file")) << e.what();
  }
}

TEST(BadMat, CorruptCompressedData) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  afford::testing::TempDir dir;
  const std::string bytes = slurp(mat);
  // Bytes inside X (the first half of the file), inside Xt, and near the end (small variables).
  for (const double where : {0.25, 0.6, 0.995}) {
    SCOPED_TRACE(where);
    std::string damaged = bytes;
    const std::size_t at = static_cast<std::size_t>(where * damaged.size());
    for (std::size_t k = at; k < at + 64; ++k) damaged[k] = static_cast<char>(~damaged[k]);
    const fs::path bad = dir / "corrupt.mat";
    spit(bad, damaged);
    const ad::Error e = read_error(bad);
    EXPECT_TRUE(has(e, "corrupt")) << e.what();
  }
  // Not a MAT file at all.
  spit(dir / "text.mat", std::string(200, 'x'));
  EXPECT_TRUE(has(read_error(dir / "text.mat"), "not a MATLAB v5 file"));
  // No such file.
  EXPECT_TRUE(has(read_error(dir / "missing.mat"), "no such file"));
}

TEST(BadMat, MissingVariable) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  afford::testing::TempDir dir;
  for (const std::string name : {"Yhigh", "Xt"}) {
    const fs::path bad = dir / ("no_" + name + ".mat");
    rewrite(mat, bad, {name}, [](matvar_t*) { return false; });
    const ad::Error e = read_error(bad);
    EXPECT_EQ(e.problem(), "variable " + name + " is missing") << e.what();
  }
}

TEST(BadMat, WrongDimensions) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  afford::testing::TempDir dir;
  // FEATURE_LENGTH that no CAD-120 layout has.
  rewrite(mat, dir / "fl.mat", {"FEATURE_LENGTH"}, [](matvar_t* v) {
    if (std::string(v->name) == "FEATURE_LENGTH") *static_cast<double*>(v->data) = 7531;
    return true;
  });
  EXPECT_TRUE(has(read_error(dir / "fl.mat"), "FEATURE_LENGTH is 7531")) << read_error(dir / "fl.mat").what();
  // Video 3's A replaced by video 4's (another segment count).
  rewrite(mat, dir / "a.mat", {"A"}, [](matvar_t* v) {
    if (std::string(v->name) == "A") {
      matvar_t* old = Mat_VarSetCell(v, 2, Mat_VarDuplicate(Mat_VarGetCell(v, 3), 1));
      Mat_VarFree(old);
    }
    return true;
  });
  const ad::Error e = read_error(dir / "a.mat");
  EXPECT_EQ(e.video(), id_of_cell(mat, 2)) << e.what();
  EXPECT_TRUE(has(e, "A is 60x")) << e.what();
  // One cell fewer in Y than videos.
  rewrite(mat, dir / "y.mat", {"Y"}, [](matvar_t* v) {
    if (std::string(v->name) == "Y") {
      // Y is a column of cells. The last one is freed before it is hidden: Mat_VarFree frees
      // only the cells the dimensions count (LeakSanitizer found it leaked), and Mat_VarWrite
      // counts them by nbytes.
      Mat_VarFree(Mat_VarSetCell(v, static_cast<int>(v->dims[0]) - 1, nullptr));
      v->dims[0] -= 1;
      v->nbytes -= v->data_size;
    }
    return true;
  });
  EXPECT_TRUE(has(read_error(dir / "y.mat"), "Y has 124 cells, expected 125")) << read_error(dir / "y.mat").what();
}

TEST(BadMat, UnknownOrInconsistentLabels) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  afford::testing::TempDir dir;
  // Sub-activity 11 (there are 10).
  rewrite(mat, dir / "y.mat", {"Y", "Yt"}, [](matvar_t* v) {
    if (std::string(v->name) == "Y") cell_data(v, 1)[0] = 11;
    if (std::string(v->name) == "Yt") cell_data(v, 1)[0] = 11;  // keep Yt consistent
    return true;
  });
  ad::Error e = read_error(dir / "y.mat");
  EXPECT_EQ(e.video(), id_of_cell(mat, 1));
  EXPECT_TRUE(has(e, "not a sub-activity label")) << e.what();
  // Two affordances for one object-segment.
  rewrite(mat, dir / "a.mat", {"A"}, [](matvar_t* v) {
    if (std::string(v->name) == "A") {
      double* a = cell_data(v, 0);
      for (int c = 0; c < 12; ++c) a[c] = 1;  // segment 1, object 1: all 12 affordances
    }
    return true;
  });
  e = read_error(dir / "a.mat");
  EXPECT_EQ(e.video(), id_of_cell(mat, 0));
  EXPECT_TRUE(has(e, "has 12 affordances")) << e.what();
  // Yt disagreeing with Y.
  rewrite(mat, dir / "yt.mat", {"Yt"}, [](matvar_t* v) {
    if (std::string(v->name) == "Yt") cell_data(v, 5)[0] = cell_data(v, 5)[0] == 1 ? 2 : 1;
    return true;
  });
  e = read_error(dir / "yt.mat");
  EXPECT_EQ(e.video(), id_of_cell(mat, 5));
  EXPECT_TRUE(has(e, "Yt differs from Y")) << e.what();
  // Unknown activity in Yhigh.keySet.
  rewrite(mat, dir / "k.mat", {"Yhigh"}, [](matvar_t* v) {
    if (std::string(v->name) == "Yhigh") {
      matvar_t* keys = Mat_VarGetStructFieldByName(v, "keySet", 0);
      static char name[] = "dancing";
      std::size_t dims[2] = {1, 7};
      Mat_VarFree(Mat_VarSetCell(keys, 0, Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims, name, 0)));
    }
    return true;
  });
  EXPECT_TRUE(has(read_error(dir / "k.mat"), "unknown activity 'dancing'"));
}

// Xt's segment part must equal X: flip one bit of X in video 1's second segment.
TEST(BadMat, XtDisagreesWithX) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  afford::testing::TempDir dir;
  rewrite(mat, dir / "x.mat", {"X"}, [](matvar_t* v) {
    if (std::string(v->name) == "X") {
      double* x = cell_data(v, 0);
      x[7530 + 900] = 1 - x[7530 + 900];  // segment 2, first skeleton bit
    }
    return true;
  });
  const ad::Error e = read_error(dir / "x.mat");
  EXPECT_EQ(e.video(), id_of_cell(mat, 0));
  EXPECT_TRUE(has(e, "differ from X's segment 2")) << e.what();
}

// Text format: damaged copies of files written from the real features.
TEST(BadText, SegmentFiles) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  ad::Dataset ds = ad::read_mat(mat);
  ds.videos = {*ds.find("0126141638")};
  afford::testing::TempDir dir;
  ad::write_text_format(ds, dir.path);
  const fs::path seg = dir / "data/0126141638_2.txt";
  const std::string good = slurp(seg);
  const std::string body = good.substr(good.find('\n'));
  const auto expect_error = [&](const std::string& content, const std::string& fragment) {
    spit(seg, content);
    try {
      ad::read_text_format(dir.path);
      ADD_FAILURE() << "no error for: " << fragment;
    } catch (const ad::Error& e) {
      EXPECT_EQ(e.file(), seg.string()) << e.what();
      EXPECT_EQ(e.video(), "0126141638") << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error("3 5 3 12 10 2" + body, "E1 = 5");
  expect_error("3 6 3 12 10 7" + body, "segment number 7");
  expect_error("3 6 3" + body, "header");
  expect_error("4 12 4 12 10 2" + body, "4 objects");
  expect_error("", "file ends before the header");
  expect_error(good.substr(0, good.size() / 2), "");  // cut in the middle of a line or before one
  std::string two = good;
  two.replace(two.find(":0", two.find('\n')), 2, ":2");
  expect_error(two, "not 0 or 1");
  std::string label = good;
  label.replace(good.find('\n') + 1, good.find(' ', good.find('\n') + 1) - good.find('\n') - 1, "13");
  expect_error(label, "affordance label 13");
  spit(seg, good);
  // A video file naming a file that does not exist.
  fs::remove(dir / "data/0126141638_1_2.txt");
  try {
    ad::read_text_format(dir.path);
    ADD_FAILURE() << "no error";
  } catch (const ad::Error& e) {
    EXPECT_EQ(e.video(), "0126141638");
    EXPECT_NE(std::string(e.what()).find("cannot find the file"), std::string::npos) << e.what();
  }
}

// Not bad input: MATLAB may store variables uncompressed (save -v6); the bulk and the small
// variables read the same either way.
TEST(MatLayouts, UncompressedVariables) {
  AFFORD_REQUIRE_CAD120(mat, kMat);
  ad::Dataset ds = ad::read_mat(mat);
  ds.videos.resize(4);  // a small file keeps the uncompressed copy quick
  afford::testing::TempDir dir;
  ad::write_mat(ds, dir / "small.mat");
  rewrite(dir / "small.mat", dir / "plain.mat", {"X", "Xt", "Y", "A", "vid_id", "Yhigh"},
          [](matvar_t*) { return true; }, MAT_COMPRESSION_NONE);
  EXPECT_LT(fs::file_size(dir / "small.mat") * 10, fs::file_size(dir / "plain.mat"));  // really plain
  EXPECT_TRUE(ad::read_mat(dir / "plain.mat").videos == ds.videos);
}
