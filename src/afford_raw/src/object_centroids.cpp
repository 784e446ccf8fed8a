#include "afford_raw/object_centroids.hpp"

#include "afford_raw/parse_error.hpp"
#include "afford_raw/text_fields.hpp"

namespace afford::raw {

CentroidTrack parse_centroids(std::string_view text, const std::filesystem::path& file) {
  CentroidTrack out;
  const RecordShape shape{"frame,x,y,z,points", 5, 5};
  for_each_record(text, file, shape, [&](const std::vector<std::string_view>& f, const TextPosition& at) {
    ObjectCentroid c;
    c.frame = parse_int(f[0], at, "frame");
    c.centroid = {parse_double(f[1], at, "x"), parse_double(f[2], at, "y"), parse_double(f[3], at, "z")};
    c.points = parse_int(f[4], at, "points");
    if (c.points < 0) throw ParseError(file, at.line, "points", "negative point count");
    if (!out.empty() && c.frame <= out.back().frame)
      throw ParseError(file, at.line, "frame", "frame numbers must increase");
    out.push_back(c);
  });
  return out;
}

CentroidTrack read_centroids(const std::filesystem::path& file) {
  return parse_centroids(read_text_file(file), file);
}

void write_centroids(const CentroidTrack& track, const std::filesystem::path& file) {
  std::string out;
  for (const auto& c : track)
    out += std::to_string(c.frame) + "," + format_double(c.centroid.x()) + "," + format_double(c.centroid.y()) +
           "," + format_double(c.centroid.z()) + "," + std::to_string(c.points) + "\n";
  write_text_file(file, out);
}

std::filesystem::path centroids_path(const std::filesystem::path& dir, const std::string& id, int k) {
  return dir / "objects" / (id + "_obj" + std::to_string(k) + "_centroids.txt");
}

}  // namespace afford::raw
