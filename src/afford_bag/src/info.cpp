// `ros2 bag info`'s layout (rosbag2_py format_bag_metadata.cpp): 19-column labels, times in local
// time with milliseconds, sizes in binary units with one decimal. One difference: rosbag2 prints
// the milliseconds without leading zeros (12.5 for 12.005 s); we print three digits.
#include <ctime>
#include <iomanip>
#include <sstream>

#include "afford_bag/bag_reader.hpp"

namespace afford::bag {

namespace {

std::string seconds_text(std::int64_t ns) {
  std::ostringstream s;
  const std::int64_t ms = ns / 1'000'000;
  s << ms / 1000 << '.' << std::setw(3) << std::setfill('0') << (ms % 1000 + 1000) % 1000;
  return s.str();
}

std::string time_point_text(std::int64_t ns) {
  const std::time_t seconds = static_cast<std::time_t>(ns / 1'000'000'000);
  std::tm local{};
  localtime_r(&seconds, &local);
  std::ostringstream s;
  s << std::put_time(&local, "%b %e %Y %H:%M:%S") << '.' << std::setw(3) << std::setfill('0')
    << (ns / 1'000'000) % 1000 << " (" << seconds_text(ns) << ")";
  return s.str();
}

std::string size_text(std::uint64_t bytes) {
  static const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double size = static_cast<double>(bytes);
  int unit = 0;
  while (size >= 1024 && unit < 4) size /= 1024, ++unit;
  std::ostringstream s;
  s << std::fixed << std::setprecision(unit == 0 ? 0 : 1) << size << ' ' << units[unit];
  return s.str();
}

}  // namespace

std::string format_info(const BagMetadata& m) {
  const std::string pad(19, ' ');
  std::ostringstream s;
  s << "\nFiles:             ";
  for (std::size_t i = 0; i < m.relative_file_paths.size(); ++i) s << (i ? pad : "") << m.relative_file_paths[i] << '\n';
  if (m.relative_file_paths.empty()) s << '\n';
  s << "Bag size:          " << size_text(m.bag_size) << '\n';
  s << "Storage id:        " << m.storage_identifier << '\n';
  s << "ROS Distro:        " << (m.ros_distro.empty() ? "unknown" : m.ros_distro) << '\n';
  s << "Duration:          " << seconds_text(m.duration) << "s\n";
  s << "Start:             " << time_point_text(m.starting_time) << '\n';
  s << "End:               " << time_point_text(m.starting_time + m.duration) << '\n';
  s << "Messages:          " << m.message_count << '\n';
  s << "Topic information: ";
  for (std::size_t i = 0; i < m.topics_with_message_count.size(); ++i) {
    const auto& t = m.topics_with_message_count[i];
    s << (i ? pad : "") << "Topic: " << t.topic_metadata.name << " | Type: " << t.topic_metadata.type
      << " | Count: " << t.message_count << " | Serialization Format: " << t.topic_metadata.serialization_format << '\n';
  }
  if (m.topics_with_message_count.empty()) s << '\n';
  return s.str();
}

}  // namespace afford::bag
