// The runtime benchmark behind `afford bench runtime`: latency (median, p99) and throughput of a
// 100-byte message and a 640x480 RGB-D image between two processes, through afford_runtime
// (Node, Publisher, Subscription; callbacks through the executor, and on the listener thread) and
// through plain Fast DDS (DataWriter/DataReader with a listener, same QoS and transports), in one
// run, with the overhead ratios against plain Fast DDS; optionally also through secured
// participants (DDS Security: authentication, access control, AES-GCM encryption), with the cost
// of encryption against the unsecured runtime.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace afford::runtime::bench {

struct Options {
  int small_round_trips = 2000;
  int image_round_trips = 200;
  int window = 8;          // messages in flight for the throughput runs
  int rounds = 20;         // the layers take turns this many times; samples are pooled
  int domain_id = -1;      // -1: $ROS_DOMAIN_ID
  bool progress = true;
  // When set, a fourth layer: afford_runtime (executor) between participants with DDS Security
  // (this keystore's `secure_enclave`, Enforce), measured in the same rounds, and the cost of
  // security as secured / unsecured afford_runtime.
  std::string secure_keystore;
  std::string secure_enclave = "/afford";
};

struct Row {
  std::string message;  // "100 B" or "640x480 RGB-D"
  std::string layer;    // "plain Fast DDS", "afford_runtime (default: executor)", "afford_runtime, listener thread",
                        // "afford_runtime, DDS Security"
  double median_us = 0, p99_us = 0;  // one-way latency (round trip / 2)
  double msgs_per_s = 0, mb_per_s = 0;
};

// Forks the echo process (before any DDS entity exists), measures, stops it, returns the rows
// and prints the table with the overhead ratios to `out`. Throws std::runtime_error on failure.
std::vector<Row> run(const Options& options, std::ostream& out);

}  // namespace afford::runtime::bench
