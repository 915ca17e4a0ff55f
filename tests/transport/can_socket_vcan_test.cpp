// CanSocket on a real vcan interface (run through hostsim/vcan/vcan-sandbox, which names it in
// $STIFFIS_CAN_IFACE). Other parties on the bus are plain raw sockets written here with
// <linux/can.h> directly, and can-utils' cansend/candump, so the socket is checked against
// independent clients, not against itself. Needs root on that kernel (ip/tc); the sandbox is.
// readme-tests: transport
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <span>
#include <string>
#include <thread>

#include <stiffis/transport/can_socket.h>
#include <stiffis/transport/candump_log.h>
#include "allocation_counter.h"
#include "loop/linux_clock.h"

namespace stiffis::transport {
namespace {

std::string iface() {
  const char* name = std::getenv("STIFFIS_CAN_IFACE");
  return name != nullptr && *name != '\0' ? name : "vcan0";
}

int sh(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

using firmware::monotonic_ns;
using firmware::realtime_ns;

// Every test here runs on one CPU, so that the order a socket receives frames in is the order
// they were sent. vcan has no echo of its own: the CAN core hands a copy of each sent frame to
// the local sockets through the receive backlog of the CPU that sent it, and a busy guest may
// run that backlog late (in ksoftirqd). Frames sent from two CPUs can then arrive out of order:
// seen once in 20 runs of the vcan suite beside another guest, the ten accepted frames of
// FullTxQueueIsCountedNeverBlocks arrived as 1..9, 0 after the thread moved CPUs mid-burst.
const bool kOnOneCpu = [] {
  const int cpu = sched_getcpu();
  if (cpu < 0) return false;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(static_cast<std::size_t>(cpu), &one);
  return sched_setaffinity(0, sizeof one, &one) == 0;
}();

// An independent raw CAN socket (blocking sends), for frames CanSocket cannot or must not make.
class RawPeer {
 public:
  explicit RawPeer(bool fd_frames = false) {
    fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    EXPECT_GE(fd_, 0) << "socket(PF_CAN): " << std::strerror(errno);
    const int on = 1;
    if (fd_frames) {
      EXPECT_EQ(::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on), 0);
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(if_nametoindex(iface().c_str()));
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0)
        << std::strerror(errno);
  }
  ~RawPeer() { ::close(fd_); }
  bool send(canid_t id, std::uint8_t len, std::uint8_t fill = 0) {
    can_frame f{};
    f.can_id = id;
    f.len = len;
    std::memset(f.data, fill, len);
    return ::write(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f);
  }
  bool send_fd(canid_t id, std::uint8_t len) {
    canfd_frame f{};
    f.can_id = id;
    f.len = len;
    return ::write(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f);
  }
  // Read one classic frame, waiting up to timeout_ms.
  bool receive(can_frame& f, int timeout_ms = 1000) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) != 1) return false;
    return ::read(fd_, &f, sizeof f) == static_cast<ssize_t>(sizeof f);
  }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// Linux stamps received frames only while some socket asks for stamps, and the first such socket
// turns stamping on from a workqueue: frames that arrive before that work has run come unstamped
// (kernel_time_ns 0). Seen once in 20 runs of the vcan suite beside another guest: all 15
// frames of a batch sent right after its socket opened. This environment holds one stamping
// socket open for the whole run (on an ID no test uses) and, before the first test, waits until
// a frame arrives stamped, so that every test sees stamping as a long-running firmware does.
class KernelStampingOn : public ::testing::Environment {
 public:
  void SetUp() override;
  void TearDown() override { socket_.close(); }

 private:
  CanSocket socket_;
};
const ::testing::Environment* const kStampingOn =
    ::testing::AddGlobalTestEnvironment(new KernelStampingOn);

SocketOptions input_filter() {
  SocketOptions o;
  for (int i = 0; i < 5; ++i)
    o.filter_ids[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(0x110 + i);
  o.filter_count = 5;
  return o;
}

// Wait for and receive one data frame (skipping nothing: any other status is returned).
IoStatus receive_wait(CanSocket& s, RxFrame& out, int timeout_ms = 1000) {
  pollfd p{s.fd(), POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) != 1) return IoStatus::kWouldBlock;
  return s.receive(out);
}

// A socket that receives data frames of one standard ID only.
SocketOptions only_id(std::uint16_t id) {
  SocketOptions o;
  o.filter_ids[0] = id;
  o.filter_count = 1;
  return o;
}

void KernelStampingOn::SetUp() {
  constexpr std::uint16_t kProbeId = 0x7F0;
  ASSERT_EQ(socket_.open(iface(), only_id(kProbeId)), OpenStatus::kOk);
  ASSERT_TRUE(socket_.has_kernel_timestamps());
  RawPeer probe;
  for (int attempt = 0; attempt < 200; ++attempt) {  // 200 x up to 10 ms
    ASSERT_TRUE(probe.send(kProbeId, 1));
    RxFrame rx;
    if (receive_wait(socket_, rx, 10) == IoStatus::kOk && rx.kernel_time_ns != 0) return;
  }
  FAIL() << "no frame came stamped within 2 s of asking the kernel for receive timestamps";
}

// A burst has reached every receiving socket once a marker frame sent after it has arrived: with
// the binary on one CPU (kOnOneCpu) looped-back frames pass one backlog in order, but a busy
// guest may run it late. Seen once in 16 runs of this test two guests at a time: 1 of a 400-frame
// flood in the socket when the test began to read. So a test that reads a burst whole waits for
// the marker first, instead of taking its first empty read as the end of the burst. Open it
// before the burst; the marker's ID is one no other socket of the tests listens to.
class DeliveryMarker {
 public:
  DeliveryMarker() { EXPECT_EQ(listener_.open(iface(), only_id(kMarkerId)), OpenStatus::kOk); }
  // Sends the marker through `send(id)`, the burst's own sender, and waits up to 5 s for it.
  template <class Send>
  bool after(Send send) {
    if (!send(kMarkerId)) return false;
    RxFrame rx;
    return receive_wait(listener_, rx, 5000) == IoStatus::kOk;
  }

 private:
  static constexpr std::uint16_t kMarkerId = 0x7F1;
  CanSocket listener_;
};

canproto::Frame frame(std::uint16_t id, std::uint8_t dlc, std::uint8_t first) {
  canproto::Frame f;
  f.id = id;
  f.dlc = dlc;
  for (std::uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(first + i);
  return f;
}

TEST(CanSocketVcan, RunsOnOneCpu) {
  ASSERT_TRUE(kOnOneCpu) << "sched_setaffinity failed";
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0) << std::strerror(errno);
  EXPECT_EQ(CPU_COUNT(&allowed), 1);
}

TEST(CanSocketVcan, OpenRefusesBadArguments) {
  CanSocket s;
  SocketOptions o;
  EXPECT_EQ(s.open("", o), OpenStatus::kBadName);
  EXPECT_EQ(s.open("a_name_of_16_chr", o), OpenStatus::kBadName);
  EXPECT_EQ(s.open("nosuchcan0", o), OpenStatus::kNoSuchInterface);
  EXPECT_EQ(s.open("lo", o), OpenStatus::kNotCanInterface);
  o.filter_count = kMaxFilters + 1;
  EXPECT_EQ(s.open(iface(), o), OpenStatus::kBadOptions);
  o.filter_count = 1;
  o.filter_ids[0] = 0x800;
  EXPECT_EQ(s.open(iface(), o), OpenStatus::kBadOptions);
  EXPECT_EQ(s.state(), LinkState::kClosed);
  EXPECT_EQ(s.fd(), -1);
  RxFrame rx;
  EXPECT_EQ(s.receive(rx), IoStatus::kClosed);
  EXPECT_EQ(s.send(frame(0x110, 8, 0)), IoStatus::kClosed);
  ASSERT_EQ(s.open(iface(), input_filter()), OpenStatus::kOk);
  EXPECT_EQ(s.open(iface(), input_filter()), OpenStatus::kAlreadyOpen);
  EXPECT_STREQ(s.interface_name(), iface().c_str());
  EXPECT_EQ(s.state(), LinkState::kUp);
}

TEST(CanSocketVcan, RoundTripWithKernelTimestamps) {
  CanSocket rx_socket;
  ASSERT_EQ(rx_socket.open(iface(), input_filter()), OpenStatus::kOk);
  ASSERT_TRUE(rx_socket.has_kernel_timestamps());
  CanSocket tx_socket;
  ASSERT_EQ(tx_socket.open(iface(), SocketOptions{}), OpenStatus::kOk);

  const std::int64_t before = realtime_ns();
  constexpr int kFrames = 200;
  for (int i = 0; i < kFrames; ++i) {
    ASSERT_EQ(tx_socket.send(frame(static_cast<std::uint16_t>(0x110 + i % 5), 8,
                                   static_cast<std::uint8_t>(i))),
              IoStatus::kOk);
  }
  std::int64_t previous = 0;
  for (int i = 0; i < kFrames; ++i) {
    RxFrame rx;
    ASSERT_EQ(receive_wait(rx_socket, rx), IoStatus::kOk) << "frame " << i;
    EXPECT_EQ(rx.frame,
              frame(static_cast<std::uint16_t>(0x110 + i % 5), 8, static_cast<std::uint8_t>(i)));
    EXPECT_GE(rx.kernel_time_ns, before);
    EXPECT_LE(rx.kernel_time_ns, realtime_ns());
    EXPECT_GE(rx.kernel_time_ns, previous);  // in order
    previous = rx.kernel_time_ns;
    EXPECT_EQ(rx.hardware_time_ns, 0);  // vcan has no hardware clock
  }
  RxFrame rx;
  EXPECT_EQ(rx_socket.receive(rx), IoStatus::kWouldBlock);
  EXPECT_EQ(rx_socket.counters().rx_frames, static_cast<std::uint32_t>(kFrames));
  EXPECT_EQ(tx_socket.counters().tx_frames, static_cast<std::uint32_t>(kFrames));
  // The sender's own frames do not come back to it (no RECV_OWN_MSGS, no matching filter).
  EXPECT_EQ(tx_socket.receive(rx), IoStatus::kWouldBlock);
}

TEST(CanSocketVcan, FiltersPassOnlyTheGivenStandardDataFrames) {
  CanSocket s;
  ASSERT_EQ(s.open(iface(), input_filter()), OpenStatus::kOk);
  RawPeer peer;
  ASSERT_TRUE(peer.send(0x555, 8));                 // foreign ID
  ASSERT_TRUE(peer.send(0x110 | CAN_EFF_FLAG, 8));  // extended, same low bits
  ASSERT_TRUE(peer.send(0x110 | CAN_RTR_FLAG, 0));  // remote frame
  ASSERT_TRUE(peer.send(0x190, 8));                 // an output ID
  ASSERT_TRUE(peer.send(0x112, 8, 0xAA));           // ours
  RxFrame rx;
  ASSERT_EQ(receive_wait(s, rx), IoStatus::kOk);
  EXPECT_EQ(rx.frame.id, 0x112);
  EXPECT_EQ(rx.frame.data[0], 0xAA);
  EXPECT_EQ(s.receive(rx), IoStatus::kWouldBlock);
  EXPECT_EQ(s.counters().rx_frames, 1u);
  EXPECT_EQ(s.counters().rx_rejected_other, 0u);  // the kernel filter did the work

  SocketOptions all;
  all.receive_all = true;
  CanSocket everything;
  ASSERT_EQ(everything.open(iface(), all), OpenStatus::kOk);
  ASSERT_TRUE(peer.send(0x555, 2));
  ASSERT_TRUE(peer.send(0x555 | CAN_EFF_FLAG, 2));
  ASSERT_EQ(receive_wait(everything, rx), IoStatus::kOk);
  EXPECT_EQ(rx.frame.id, 0x555);
  EXPECT_EQ(rx.frame.dlc, 2);
  EXPECT_EQ(everything.receive(rx), IoStatus::kWouldBlock);  // extended never passes

  CanSocket none;  // filter_count 0: no data frames at all
  ASSERT_EQ(none.open(iface(), SocketOptions{}), OpenStatus::kOk);
  ASSERT_TRUE(peer.send(0x110, 8));
  ASSERT_EQ(receive_wait(s, rx), IoStatus::kOk);       // delivered to the filtered socket...
  EXPECT_EQ(none.receive(rx), IoStatus::kWouldBlock);  // ...but not to this one
}

TEST(CanSocketVcan, ErrorFramesAreCountedByClass) {
  CanSocket s;
  ASSERT_EQ(s.open(iface(), input_filter()), OpenStatus::kOk);
  RawPeer peer;
  // vcan never raises bus errors itself; a raw socket may inject error frames, which the kernel
  // delivers to every socket whose CAN_RAW_ERR_FILTER matches.
  ASSERT_TRUE(peer.send(CAN_ERR_FLAG | CAN_ERR_CRTL | CAN_ERR_BUSOFF, CAN_ERR_DLC));
  ASSERT_TRUE(peer.send(CAN_ERR_FLAG | CAN_ERR_ACK, CAN_ERR_DLC));
  ASSERT_TRUE(peer.send(CAN_ERR_FLAG | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_LOSTARB, CAN_ERR_DLC));
  ASSERT_TRUE(peer.send(CAN_ERR_FLAG | CAN_ERR_TX_TIMEOUT | CAN_ERR_BUSERROR | CAN_ERR_RESTARTED,
                        CAN_ERR_DLC));
  RxFrame rx;
  for (int i = 0; i < 4; ++i) ASSERT_EQ(receive_wait(s, rx), IoStatus::kErrorFrame) << i;
  const TransportCounters& c = s.counters();
  EXPECT_EQ(c.rx_error_frames, 4u);
  EXPECT_EQ(c.err_controller, 1u);
  EXPECT_EQ(c.err_bus_off, 1u);
  EXPECT_EQ(c.err_no_ack, 1u);
  EXPECT_EQ(c.err_protocol, 1u);
  EXPECT_EQ(c.err_transceiver, 1u);
  EXPECT_EQ(c.err_lost_arbitration, 1u);
  EXPECT_EQ(c.err_tx_timeout, 1u);
  EXPECT_EQ(c.err_bus_error, 1u);
  EXPECT_EQ(c.err_restarted, 1u);
  EXPECT_EQ(c.rx_frames, 0u);

  SocketOptions quiet = input_filter();
  quiet.receive_errors = false;
  CanSocket deaf;
  ASSERT_EQ(deaf.open(iface(), quiet), OpenStatus::kOk);
  ASSERT_TRUE(peer.send(CAN_ERR_FLAG | CAN_ERR_BUSOFF, CAN_ERR_DLC));
  ASSERT_EQ(receive_wait(s, rx), IoStatus::kErrorFrame);
  EXPECT_EQ(deaf.receive(rx), IoStatus::kWouldBlock);
}

TEST(CanSocketVcan, CanFdFramesAreRefusedAndCounted) {
  int mtu = 0;
  {
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, iface().c_str(), IFNAMSIZ - 1);
    RawPeer probe;
    ASSERT_EQ(::ioctl(probe.fd(), SIOCGIFMTU, &ifr), 0);
    mtu = ifr.ifr_mtu;
  }
  ASSERT_EQ(mtu, static_cast<int>(CANFD_MTU)) << "vcan is created FD-capable by default";
  CanSocket s;
  ASSERT_EQ(s.open(iface(), input_filter()), OpenStatus::kOk);
  RawPeer fd_peer(true);
  ASSERT_TRUE(fd_peer.send_fd(0x110, 12));
  ASSERT_TRUE(fd_peer.send_fd(0x111, 8));  // FD format even with 8 bytes: still refused
  ASSERT_TRUE(fd_peer.send(0x111, 8));     // classic: accepted
  RxFrame rx;
  EXPECT_EQ(receive_wait(s, rx), IoStatus::kRejected);
  EXPECT_EQ(receive_wait(s, rx), IoStatus::kRejected);
  EXPECT_EQ(receive_wait(s, rx), IoStatus::kOk);
  EXPECT_EQ(s.counters().rx_rejected_fd, 2u);
  EXPECT_EQ(s.counters().rx_frames, 1u);
}

TEST(CanSocketVcan, ReceiveBatchKeepsOrderSkipsRefusedFramesAndSaysWhenDrained) {
  CanSocket s;
  ASSERT_EQ(s.open(iface(), input_filter()), OpenStatus::kOk);
  RawPeer peer(true);
  DeliveryMarker marker;
  // 20 frames in: 19 classic (data byte 0 = their order) and one FD frame at position 5.
  for (std::uint8_t i = 0; i < 20; ++i) {
    if (i == 5) {
      ASSERT_TRUE(peer.send_fd(0x111, 12));
    } else {
      ASSERT_TRUE(peer.send(0x110, 8, i));
    }
  }
  ASSERT_TRUE(marker.after([&](std::uint16_t id) { return peer.send(id, 1); }));
  std::array<RxFrame, kMaxBatchFrames + 4> out{};  // longer than one call takes
  const ReceiveBatch first = s.receive_batch(out);
  EXPECT_EQ(first.status, IoStatus::kOk);
  EXPECT_EQ(first.consumed, kMaxBatchFrames);
  EXPECT_EQ(first.frames, kMaxBatchFrames - 1);
  EXPECT_FALSE(first.drained);
  std::uint8_t expected = 0;
  for (std::size_t k = 0; k < first.frames; ++k, ++expected) {
    if (expected == 5) ++expected;
    EXPECT_EQ(out[k].frame.data[0], expected) << "frame " << k;
    EXPECT_NE(out[k].kernel_time_ns, 0);
  }
  const ReceiveBatch second = s.receive_batch(out);
  EXPECT_EQ(second.consumed, 20 - kMaxBatchFrames);
  EXPECT_EQ(second.frames, 20 - kMaxBatchFrames);
  EXPECT_TRUE(second.drained);
  for (std::size_t k = 0; k < second.frames; ++k, ++expected) {
    EXPECT_EQ(out[k].frame.data[0], expected) << "frame " << k;
  }
  const ReceiveBatch empty = s.receive_batch(out);
  EXPECT_EQ(empty.status, IoStatus::kWouldBlock);
  EXPECT_EQ(empty.consumed, 0u);
  EXPECT_TRUE(empty.drained);
  EXPECT_EQ(s.counters().rx_frames, 19u);
  EXPECT_EQ(s.counters().rx_rejected_fd, 1u);
}

TEST(CanSocketVcan, BufferRequestsAreGrantedAndReported) {
  CanSocket plain;
  ASSERT_EQ(plain.open(iface(), input_filter()), OpenStatus::kOk);
  SocketOptions o = input_filter();
  o.receive_buffer_bytes = 4 * plain.receive_buffer_bytes();
  o.send_buffer_bytes = 4 * plain.send_buffer_bytes();
  CanSocket big;
  ASSERT_EQ(big.open(iface(), o), OpenStatus::kOk);
  // Root in the sandbox: the FORCE options pass net.core.[rw]mem_max; the kernel reports twice
  // the payload asked.
  EXPECT_GE(big.receive_buffer_bytes(), o.receive_buffer_bytes);
  EXPECT_GE(big.send_buffer_bytes(), o.send_buffer_bytes);
  // And it holds what it says: a flood larger than the default socket keeps stays whole.
  CanSocket sender;
  ASSERT_EQ(sender.open(iface(), SocketOptions{}), OpenStatus::kOk);
  DeliveryMarker marker;
  constexpr int kFlood = 400;
  for (int i = 0; i < kFlood; ++i) ASSERT_EQ(sender.send(frame(0x113, 8, 1)), IoStatus::kOk);
  ASSERT_TRUE(marker.after(
      [&](std::uint16_t id) { return sender.send(frame(id, 1, 0)) == IoStatus::kOk; }));
  std::array<RxFrame, kMaxBatchFrames> out{};
  std::size_t received = 0;
  for (ReceiveBatch got = big.receive_batch(out); got.consumed > 0; got = big.receive_batch(out))
    received += got.frames;
  EXPECT_EQ(received, static_cast<std::size_t>(kFlood));
  EXPECT_EQ(big.counters().rx_overflow_drops, 0u);
  // The default-sized socket saw the same flood and could not keep it (the kernel reports its
  // drops with the next frame queued).
  std::size_t plain_kept = 0;
  for (ReceiveBatch got = plain.receive_batch(out); got.consumed > 0;
       got = plain.receive_batch(out))
    plain_kept += got.frames;
  ASSERT_EQ(sender.send(frame(0x113, 8, 2)), IoStatus::kOk);
  RxFrame last;
  ASSERT_EQ(receive_wait(plain, last), IoStatus::kOk);
  EXPECT_LT(plain_kept, static_cast<std::size_t>(kFlood));
  EXPECT_EQ(plain_kept + plain.counters().rx_overflow_drops, static_cast<std::size_t>(kFlood));
  std::printf("receive buffer: default %d bytes held %zu of %d frames; asked %d, granted %d\n",
              plain.receive_buffer_bytes(), plain_kept, kFlood, o.receive_buffer_bytes,
              big.receive_buffer_bytes());
}

TEST(CanSocketVcan, ReceiveQueueOverflowIsCountedExactly) {
  SocketOptions o = input_filter();
  o.receive_buffer_bytes = 1;  // the kernel rounds up to its minimum: a few frames only
  CanSocket slow;
  ASSERT_EQ(slow.open(iface(), o), OpenStatus::kOk);
  CanSocket sender;
  ASSERT_EQ(sender.open(iface(), SocketOptions{}), OpenStatus::kOk);
  DeliveryMarker marker;
  constexpr int kFlood = 400;
  for (int i = 0; i < kFlood; ++i) ASSERT_EQ(sender.send(frame(0x113, 8, 1)), IoStatus::kOk);
  ASSERT_TRUE(marker.after(
      [&](std::uint16_t id) { return sender.send(frame(id, 1, 0)) == IoStatus::kOk; }));
  RxFrame rx;
  while (slow.receive(rx) == IoStatus::kOk) {
  }
  // The kernel reports its drop total with the next frame queued after the drops.
  ASSERT_EQ(sender.send(frame(0x113, 8, 2)), IoStatus::kOk);
  ASSERT_EQ(receive_wait(slow, rx), IoStatus::kOk);
  EXPECT_EQ(rx.frame.data[0], 2);
  const TransportCounters& c = slow.counters();
  EXPECT_GT(c.rx_overflow_drops, 0u);
  EXPECT_EQ(c.rx_frames + c.rx_overflow_drops, static_cast<std::uint32_t>(kFlood + 1));
  std::printf("rcvbuf minimum held %u of %d frames; %u drops counted\n", c.rx_frames - 1, kFlood,
              c.rx_overflow_drops);
}

TEST(CanSocketVcan, FullTxQueueIsCountedNeverBlocks) {
  // A plug qdisc holds every frame until released; its byte limit makes the queue full after
  // 160 / 16 (skb length of a classic frame) = 10 frames, so the rest get ENOBUFS.
  const std::string dev = iface();
  ASSERT_EQ(sh("tc qdisc replace dev " + dev + " root plug limit 160"), 0)
      << "tc plug qdisc unavailable (sch_plug module)";
  ASSERT_EQ(sh("tc qdisc change dev " + dev + " root plug block"), 0);
  RawPeer listener;
  CanSocket s;
  ASSERT_EQ(s.open(dev, SocketOptions{}), OpenStatus::kOk);
  constexpr int kSends = 25;
  int ok = 0;
  int full = 0;
  const std::int64_t start = monotonic_ns();
  for (int i = 0; i < kSends; ++i) {
    const IoStatus st = s.send(frame(0x190, 8, static_cast<std::uint8_t>(i)));
    if (st == IoStatus::kOk) ++ok;
    if (st == IoStatus::kWouldBlock) ++full;
  }
  const std::int64_t elapsed = monotonic_ns() - start;
  EXPECT_EQ(ok, 10);
  EXPECT_EQ(full, kSends - 10);
  EXPECT_EQ(s.counters().tx_queue_full, static_cast<std::uint32_t>(kSends - 10));
  EXPECT_EQ(s.counters().tx_frames, 10u);
  EXPECT_LT(elapsed, 1'000'000'000);  // generous: the point is that nothing waited
  // vcan (echo off) loops frames back to local sockets in the CAN core when the qdisc accepts
  // them, so the listener sees exactly the ten accepted frames, in order, and none refused.
  can_frame f;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(listener.receive(f)) << i;
    EXPECT_EQ(f.data[0], i);
  }
  EXPECT_FALSE(listener.receive(f, 100));
  ASSERT_EQ(sh("tc qdisc change dev " + dev + " root plug release_indefinite"), 0);
  EXPECT_EQ(sh("tc qdisc del dev " + dev + " root"), 0);
  EXPECT_EQ(s.send(frame(0x190, 8, 0)), IoStatus::kOk);
}

// Call service() with the real monotonic clock until the socket is up again or timeout_ms.
bool service_until_up(CanSocket& s, int timeout_ms) {
  const std::int64_t end = monotonic_ns() + std::int64_t{timeout_ms} * 1'000'000;
  while (monotonic_ns() < end) {
    s.service(monotonic_ns());
    if (s.state() == LinkState::kUp) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

TEST(CanSocketVcan, SurvivesInterfaceDownUpAndRecreation) {
  const std::string dev = iface();
  SocketOptions o = input_filter();
  o.reopen_min_backoff_ns = 2'000'000;
  o.reopen_max_backoff_ns = 50'000'000;
  CanSocket s;
  ASSERT_EQ(s.open(dev, o), OpenStatus::kOk);
  const int fd = s.fd();
  const std::uint32_t generation = s.generation();
  RawPeer peer;
  RxFrame rx;
  ASSERT_TRUE(peer.send(0x110, 8, 1));
  ASSERT_EQ(receive_wait(s, rx), IoStatus::kOk);

  // Down with no traffic: seen through POLLERR/SO_ERROR by service().
  ASSERT_EQ(sh("ip link set " + dev + " down"), 0);
  s.service(monotonic_ns());
  EXPECT_EQ(s.state(), LinkState::kDown);
  EXPECT_EQ(s.counters().link_down_events, 1u);
  EXPECT_EQ(s.send(frame(0x190, 8, 0)), IoStatus::kDown);
  EXPECT_EQ(s.counters().tx_while_down, 1u);
  EXPECT_EQ(s.receive(rx), IoStatus::kDown);
  // While the interface stays down, service() keeps backing off and never reopens.
  EXPECT_FALSE(service_until_up(s, 100));
  EXPECT_EQ(s.counters().reopen_attempts, 0u);

  ASSERT_EQ(sh("ip link set " + dev + " up"), 0);
  ASSERT_TRUE(service_until_up(s, 2000));
  EXPECT_EQ(s.fd(), fd);  // same descriptor number: the loop's poll set stays valid
  EXPECT_EQ(s.generation(), generation + 1);
  EXPECT_EQ(s.counters().reopens, 1u);
  RawPeer peer_after;  // the old peer has its own pending ENETDOWN
  ASSERT_TRUE(peer_after.send(0x111, 8, 2));
  ASSERT_EQ(receive_wait(s, rx), IoStatus::kOk);
  EXPECT_EQ(rx.frame.id, 0x111);
  EXPECT_EQ(s.send(frame(0x190, 8, 0)), IoStatus::kOk);

  // Interface deleted and created again (new ifindex): the old binding is dead, a reopen fixes it.
  ASSERT_EQ(sh("ip link del " + dev + " && ip link add dev " + dev + " type vcan && ip link set " +
               dev + " up"),
            0);
  s.service(monotonic_ns());
  if (s.state() == LinkState::kUp) {
    // Not yet noticed (no pending error); the next I/O reports it.
    (void)s.send(frame(0x190, 8, 0));
    (void)s.receive(rx);
    s.service(monotonic_ns());
  }
  EXPECT_EQ(s.state(), LinkState::kDown);
  ASSERT_TRUE(service_until_up(s, 2000));
  EXPECT_EQ(s.fd(), fd);
  RawPeer fresh_peer;  // bound to the new interface
  ASSERT_TRUE(fresh_peer.send(0x112, 8, 3));
  ASSERT_EQ(receive_wait(s, rx), IoStatus::kOk);
  EXPECT_EQ(rx.frame.data[0], 3);
  EXPECT_EQ(s.counters().reopens, 2u);
  EXPECT_EQ(s.counters().link_down_events, 2u);
}

TEST(CanSocketVcan, SendBatchQueuesInOrderAndSurvivesTwoDownUpCycles) {
  const std::string dev = iface();
  SocketOptions o;
  o.reopen_min_backoff_ns = 2'000'000;
  o.reopen_max_backoff_ns = 50'000'000;
  CanSocket s;
  ASSERT_EQ(s.open(dev, o), OpenStatus::kOk);
  std::array<canproto::Frame, 20> frames{};  // more than kMaxBatchFrames: two sendmmsg calls
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i] = frame(0x110, 8, static_cast<std::uint8_t>(i));
  }
  std::uint32_t expected_sent = 0;
  std::uint32_t expected_down = 0;
  for (int cycle = 0; cycle < 2; ++cycle) {
    SCOPED_TRACE(cycle);
    {
      RawPeer listener;
      const BatchResult sent = s.send_batch(frames);
      EXPECT_EQ(sent.status, IoStatus::kOk);
      EXPECT_EQ(sent.queued, frames.size());
      expected_sent += static_cast<std::uint32_t>(frames.size());
      EXPECT_EQ(s.counters().tx_frames, expected_sent);
      can_frame f;
      for (std::size_t i = 0; i < frames.size(); ++i) {
        ASSERT_TRUE(listener.receive(f)) << i;
        EXPECT_EQ(f.data[0], i);
      }
    }
    ASSERT_EQ(sh("ip link set " + dev + " down"), 0);
    // The first batch while down finds the link gone (kernel ENETDOWN), later ones are refused
    // without a syscall; every frame is counted once as sent while down.
    const BatchResult refused = s.send_batch(frames);
    EXPECT_EQ(refused.status, IoStatus::kDown);
    EXPECT_EQ(refused.queued, 0u);
    EXPECT_EQ(s.state(), LinkState::kDown);
    EXPECT_EQ(s.send_batch(frames).status, IoStatus::kDown);
    expected_down += 2 * static_cast<std::uint32_t>(frames.size());
    EXPECT_EQ(s.counters().tx_while_down, expected_down);
    EXPECT_FALSE(service_until_up(s, 50));
    ASSERT_EQ(sh("ip link set " + dev + " up"), 0);
    ASSERT_TRUE(service_until_up(s, 2000));
    EXPECT_EQ(s.counters().link_down_events, static_cast<std::uint32_t>(cycle + 1));
    EXPECT_EQ(s.counters().reopens, static_cast<std::uint32_t>(cycle + 1));
  }
  // After the second reopen the socket sends again, and nothing was counted twice.
  RawPeer listener;
  EXPECT_EQ(s.send_batch(std::span<const canproto::Frame>(frames.data(), 3)).queued, 3u);
  // Received here, not left in flight: after the down/up the interface has a queueing qdisc,
  // whose softirq may deliver them late, into the next test's sockets.
  for (std::size_t i = 0; i < 3; ++i) {
    can_frame f;
    ASSERT_TRUE(listener.receive(f)) << i;
    EXPECT_EQ(f.data[0], i);
  }
  EXPECT_EQ(s.counters().tx_frames, expected_sent + 3);
  EXPECT_EQ(s.counters().tx_while_down, expected_down);
  EXPECT_EQ(s.counters().tx_errors, 0u);
  canproto::Frame bad = frame(0x110, 8, 0);
  bad.dlc = 9;
  const std::array<canproto::Frame, 2> with_bad{frames[0], bad};
  const BatchResult refused = s.send_batch(with_bad);
  EXPECT_EQ(refused.status, IoStatus::kError);
  EXPECT_EQ(refused.queued, 0u);
  EXPECT_EQ(s.counters().tx_errors, 2u);
}

TEST(CanSocketVcan, CanUtilsRoundTrip) {
  const std::string dev = iface();
  CanSocket s;
  ASSERT_EQ(s.open(dev, input_filter()), OpenStatus::kOk);

  // cansend -> our socket.
  ASSERT_EQ(sh("cansend " + dev + " 113#11223344556677AB"), 0);
  RxFrame rx;
  ASSERT_EQ(receive_wait(s, rx), IoStatus::kOk);
  canproto::Frame expected;
  expected.id = 0x113;
  expected.dlc = 8;
  expected.data = {0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0xAB};
  EXPECT_EQ(rx.frame, expected);

  // our socket -> candump -L (log format on stdout), parsed with our own candump reader.
  const std::string log = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                          "/stiffis-candump-" + std::to_string(getpid()) + ".log";
  ASSERT_EQ(sh("(timeout 20 candump -L -n 1 " + dev + ",191:7FF > " + log + " 2>&1 &)"), 0);
  canproto::Frame sent;
  sent.id = 0x191;
  sent.dlc = 8;
  sent.data = {4, 2, 0x3F, 0, 0xD2, 0x04, 9, 0x5A};
  std::string line;
  for (int attempt = 0; attempt < 200 && line.empty(); ++attempt) {  // until candump listens
    ASSERT_EQ(s.send(sent), IoStatus::kOk);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream in(log);
    std::getline(in, line);
  }
  std::remove(log.c_str());
  ASSERT_FALSE(line.empty()) << "candump printed nothing";
  CandumpRecord record;
  ASSERT_EQ(parse_candump_line(line, record), CandumpParse::kOk) << line;
  EXPECT_EQ(record.frame, sent) << line;
  EXPECT_STREQ(record.interface.data(), dev.c_str());
  EXPECT_NEAR(static_cast<double>(record.time_us) * 1e3, static_cast<double>(realtime_ns()), 30e9);
}

TEST(CanSocketVcan, SendAndReceiveDoNotAllocate) {
  CanSocket rx_socket;
  ASSERT_EQ(rx_socket.open(iface(), input_filter()), OpenStatus::kOk);
  CanSocket tx_socket;
  ASSERT_EQ(tx_socket.open(iface(), SocketOptions{}), OpenStatus::kOk);
  int received = 0;
  {
    stiffis::test::AllocationScope scope;
    for (int i = 0; i < 1000; ++i) {
      ASSERT_EQ(tx_socket.send(frame(0x110, 8, static_cast<std::uint8_t>(i))), IoStatus::kOk);
      const std::array<canproto::Frame, 2> pair{frame(0x111, 8, 0), frame(0x112, 8, 0)};
      ASSERT_EQ(tx_socket.send_batch(pair).queued, 2u);
      if (i % 2 == 0) {
        RxFrame rx;
        while (rx_socket.receive(rx) == IoStatus::kOk) ++received;
      } else {
        std::array<RxFrame, 4> batch;
        for (ReceiveBatch got = rx_socket.receive_batch(batch); got.consumed > 0;
             got = rx_socket.receive_batch(batch)) {
          received += static_cast<int>(got.frames);
        }
      }
      tx_socket.service(monotonic_ns());
      rx_socket.service(monotonic_ns(), 0);
    }
    EXPECT_EQ(scope.count(), 0u);
  }
  RxFrame rx;
  while (receive_wait(rx_socket, rx, 100) == IoStatus::kOk) ++received;
  EXPECT_EQ(received, 3000);
}

}  // namespace
}  // namespace stiffis::transport
