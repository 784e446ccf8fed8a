// Service<Srv>: answers requests on `rq/<name>Request` with replies on `rr/<name>Reply`,
// correlated the way rmw_fastrtps does: the reply's related_sample_identity carries the
// request's sequence number and the GUID the client named (its reply reader) or, for clients
// that name none, the request writer's GUID.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "afford_runtime/qos.hpp"
#include "afford_runtime/type_support.hpp"
#include "afford_runtime/waitable.hpp"

namespace afford::runtime {

class Context;

struct RequestId {
  std::array<uint8_t, 16> guid{};  // whom to answer
  int64_t sequence_number = 0;
};

class ServiceBase : public Waitable {
 public:
  ServiceBase(std::shared_ptr<Context> ctx, const std::string& fq_name, const TypeInfo& request,
              const TypeInfo& response, const QoS& qos, std::shared_ptr<CallbackGroup> group);
  ~ServiceBase() override;
  const std::string& service_name() const { return name_; }
  uint64_t dropped_count() const;  // malformed requests
  // GUIDs (32 hex digits) of the request reader and the reply writer, which rmw_fastrtps lists
  // among the node's readers and writers in ros_discovery_info.
  std::string request_reader_gid() const;
  std::string reply_writer_gid() const;

 protected:
  bool take_request(void* request, RequestId* id);
  bool send_response(const RequestId& id, void* response);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string name_;
};

template <class Srv>
class Service : public ServiceBase {
 public:
  using Request = typename Srv::Request;
  using Response = typename Srv::Response;
  using Callback = std::function<void(const Request&, Response&)>;

  Service(std::shared_ptr<Context> ctx, const std::string& fq_name, Callback cb, const QoS& qos,
          std::shared_ptr<CallbackGroup> group)
      : ServiceBase(std::move(ctx), fq_name, type_info<Request>(), type_info<Response>(), qos,
                    std::move(group)),
        cb_(std::move(cb)) {}

  std::function<void()> take_work() override {
    auto req = std::make_shared<Request>();
    auto id = std::make_shared<RequestId>();
    if (!take_request(req.get(), id.get())) return {};
    auto self = std::static_pointer_cast<Service<Srv>>(shared_from_this());
    return [self, req, id] {
      Response resp;
      self->cb_(*req, resp);
      self->send_response(*id, &resp);
    };
  }

 private:
  Callback cb_;
};

}  // namespace afford::runtime
