// cyclone_string_reader DOMAIN TOPIC COUNT TIMEOUT_S [INTERFACE]: a Cyclone DDS participant that
// reads std_msgs/String samples from the DDS topic TOPIC (e.g. rt/words) and prints each one's
// data on a line of its own. Exits 0 after COUNT samples, 1 when TIMEOUT_S passes first, 2 on
// bad arguments or a Cyclone error. With INTERFACE, Cyclone uses that network interface only (the
// other robot's NIC); discovery is Cyclone's default SPDP multicast, as a stock ROS 2 node's.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <dds/dds.h>

extern "C" {
#include "cyclone/std_msgs/msg/String.h"
}

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s DOMAIN TOPIC COUNT TIMEOUT_S [INTERFACE]\n", argv[0]);
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const std::string topic = argv[2];
  const int count = std::atoi(argv[3]);
  const double timeout_s = std::atof(argv[4]);
  if (argc > 5) {
    const std::string uri = std::string("<CycloneDDS><Domain id=\"any\"><General><Interfaces>") +
                            "<NetworkInterface name=\"" + argv[5] + "\"/></Interfaces></General></Domain></CycloneDDS>";
    setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  }
  const dds_entity_t participant = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
  if (participant < 0) {
    std::fprintf(stderr, "cannot create a Cyclone participant: %s\n", dds_strretcode(participant));
    return 2;
  }
  const dds_entity_t t = dds_create_topic(participant, &std_msgs_msg_dds__String__desc, topic.c_str(), nullptr, nullptr);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t reader = t > 0 ? dds_create_reader(participant, t, q, nullptr) : t;
  dds_delete_qos(q);
  if (reader < 0) {
    std::fprintf(stderr, "cannot create a Cyclone reader on '%s': %s\n", topic.c_str(), dds_strretcode(reader));
    dds_delete(participant);
    return 2;
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int got = 0;
  while (got < count && std::chrono::steady_clock::now() < until) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const int n = dds_take(reader, samples, &info, 1, 1);
    if (n > 0 && info.valid_data) {
      std::printf("%s\n", static_cast<std_msgs_msg_dds__String_*>(samples[0])->data);
      std::fflush(stdout);
      ++got;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  dds_delete(participant);
  if (got < count) {
    std::fprintf(stderr, "%d of %d samples on '%s' within %.0f s\n", got, count, topic.c_str(), timeout_s);
    return 1;
  }
  return 0;
}
