// One typed service call from a verb, as `ros2 lifecycle` and `ros2 component` make them: a
// session that waits for this one service only (not the whole graph), up to 5 s to find it and
// `reply_timeout` for the answer; a missing server ends the verb with exit code 1 and ROS 2's
// wording (`not_found`, e.g. "Node not found: "), any other failure with its message.
#pragma once

#include <chrono>
#include <string>

#include "afford_introspection/tools.hpp"
#include "verb_registry.hpp"

namespace afford::cli {

template <class Srv>
typename Srv::Response call_service(const std::string& service, const typename Srv::Request& req,
                                    const std::string& not_found, std::chrono::milliseconds reply_timeout) {
  using namespace std::chrono_literals;
  auto session = introspection::open_session(0ms);
  try {
    return introspection::call<Srv>(session, service, req, 5s, reply_timeout);
  } catch (const introspection::ServiceNotFound& e) {
    throw ExitError{1, not_found + e.what()};
  } catch (const std::runtime_error& e) {
    throw ExitError{1, e.what()};
  }
}

}  // namespace afford::cli
