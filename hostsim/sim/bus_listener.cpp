#include "sim/bus_listener.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <vector>

namespace stiffis::hostsim {
namespace {

constexpr std::size_t kBatch = 64;
constexpr int kWantedBufferBytes = 8 << 20;  // ~8k frames of skb overhead: seconds of traffic

}  // namespace

BusListener::~BusListener() {
  if (fd_ >= 0) ::close(fd_);
}

bool BusListener::open(const std::string& interface, std::span<const std::uint16_t> ids,
                       std::string& error) {
  const auto fail = [&](const char* what) {
    error = std::string("CAN interface '") + interface + "': " + what + ": " + std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return false;
  };
  fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd_ < 0) return fail("socket(PF_CAN)");
  const unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) return fail("no such interface");
  std::vector<can_filter> filters;
  for (const auto id : ids) filters.push_back({id, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG});
  if (ids.empty()) filters.push_back({0, CAN_EFF_FLAG | CAN_RTR_FLAG});  // all standard data
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                 static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0)
    return fail("CAN_RAW_FILTER");
  const int one = 1;
  if (setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) != 0)
    return fail("SO_TIMESTAMPNS");
  if (setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) != 0) return fail("SO_RXQ_OVFL");
  // Root (the sandbox) may exceed rmem_max; otherwise the kernel caps the plain request.
  if (setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &kWantedBufferBytes, sizeof kWantedBufferBytes) !=
      0)
    (void)setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &kWantedBufferBytes, sizeof kWantedBufferBytes);
  socklen_t length = sizeof buffer_bytes_;
  (void)getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buffer_bytes_, &length);
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) return fail("bind");
  return true;
}

std::size_t BusListener::read(std::span<BusFrame> out, int timeout_ms) {
  if (fd_ < 0 || out.empty()) return 0;
  pollfd pfd{fd_, POLLIN, 0};
  if (::poll(&pfd, 1, timeout_ms) <= 0) return 0;
  std::array<can_frame, kBatch> frames{};
  std::array<iovec, kBatch> iov{};
  std::array<mmsghdr, kBatch> msgs{};
  std::array<std::array<char, CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))>,
             kBatch>
      control{};
  std::size_t count = 0;
  while (count < out.size()) {
    const std::size_t want = std::min(kBatch, out.size() - count);
    for (std::size_t k = 0; k < want; ++k) {
      iov[k] = {&frames[k], sizeof(can_frame)};
      msgs[k] = {};
      msgs[k].msg_hdr.msg_iov = &iov[k];
      msgs[k].msg_hdr.msg_iovlen = 1;
      msgs[k].msg_hdr.msg_control = control[k].data();
      msgs[k].msg_hdr.msg_controllen = control[k].size();
    }
    const int n = ::recvmmsg(fd_, msgs.data(), static_cast<unsigned>(want), MSG_DONTWAIT, nullptr);
    if (n <= 0) {
      if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) ++errors_;
      break;
    }
    for (int k = 0; k < n; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      msghdr& h = msgs[kk].msg_hdr;
      std::int64_t t_ns = 0;
      for (cmsghdr* c = CMSG_FIRSTHDR(&h); c != nullptr; c = CMSG_NXTHDR(&h, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
          timespec ts{};
          std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
          t_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
        } else if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
          std::uint32_t dropped = 0;
          std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
          if (!overflow_seen_) overflow_base_ = 0;
          overflow_seen_ = true;
          overflow_total_ = dropped;
        }
      }
      const can_frame& f = frames[kk];
      if (msgs[kk].msg_len != sizeof(can_frame) ||
          (f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0)
        continue;
      BusFrame& b = out[count++];
      b.frame.id = static_cast<std::uint16_t>(f.can_id & CAN_SFF_MASK);
      b.frame.dlc = f.len > 8 ? 8 : f.len;
      b.frame.data = {};
      std::memcpy(b.frame.data.data(), f.data, b.frame.dlc);
      b.kernel_time_ns = t_ns;
    }
    if (static_cast<std::size_t>(n) < want) break;
  }
  return count;
}

}  // namespace stiffis::hostsim
