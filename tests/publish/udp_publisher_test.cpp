// The UDP publisher on real loopback sockets: every destination gets each
// datagram, a send never blocks and a refused one is counted, the streams
// keep their rates, SIGHUP's new destinations take over.
#include "daemon/udp_publisher.h"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "udp_socket.h"

namespace navd::daemon {
namespace {

UdpOutputConfig to(const std::string& nav, const std::string& status, const std::string& nmea) {
  UdpOutputConfig c;
  c.nav.destinations = {nav};
  c.status.destinations = {status};
  c.nmea.destinations = {nmea};
  return c;
}

TEST(UdpPublisher, EveryDestinationOfAStreamGetsTheDatagram) {
  test::LoopbackReceiver a, b, n;
  UdpOutputConfig c = to(a.address(), a.address(), n.address());
  c.nav.destinations.push_back(b.address());
  UdpPublisher pub(c);
  EXPECT_EQ(pub.destination_count(UdpStream::Nav), 2u);
  const std::string nav = R"({"class":"NAV"})";
  EXPECT_EQ(pub.send(UdpStream::Nav, nav.data(), nav.size()), 2);
  EXPECT_EQ(a.receive(), nav);
  EXPECT_EQ(b.receive(), nav);
  const std::string gga = "$GNGGA,...*00\r\n";
  EXPECT_EQ(pub.send(UdpStream::Nmea, gga.data(), gga.size()), 1);
  EXPECT_EQ(n.receive(), gga);
  EXPECT_EQ(a.receive(50), "") << "NMEA went to the NAV listener";
  EXPECT_EQ(pub.counters(UdpStream::Nav).sent, 2);
  EXPECT_EQ(pub.counters(UdpStream::Nmea).sent, 1);
  EXPECT_EQ(pub.counters(UdpStream::Status).sent, 0);
}

TEST(UdpPublisher, SocketIsNonBlocking) {
  test::LoopbackReceiver a;
  UdpPublisher pub(to(a.address(), a.address(), a.address()));
  EXPECT_TRUE(fcntl(pub.fd(), F_GETFL) & O_NONBLOCK);
}

TEST(UdpPublisher, ARefusedDatagramIsCountedNotRetried) {
  test::LoopbackReceiver a;
  UdpPublisher pub(to(a.address(), a.address(), a.address()));
  const std::string huge(70000, 'x');  // over UDP's 65507-byte limit: EMSGSIZE
  EXPECT_EQ(pub.send(UdpStream::Status, huge.data(), huge.size()), 0);
  EXPECT_EQ(pub.counters(UdpStream::Status).failed, 1);
  EXPECT_EQ(pub.counters(UdpStream::Status).last_errno, EMSGSIZE);
  EXPECT_EQ(pub.counters(UdpStream::Status).sent, 0);
  EXPECT_EQ(a.receive(50), "");
}

TEST(UdpPublisher, AFloodNeverBlocksAndEverySendIsAccounted) {
  test::LoopbackReceiver sink;  // never read: its buffer fills and the kernel drops
  UdpPublisher pub(to(sink.address(), sink.address(), sink.address()));
  const int small = 1;  // the kernel's minimum send buffer
  setsockopt(pub.fd(), SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
  const std::string d(1400, 'n');
  const int n = 20000;
  for (int i = 0; i < n; ++i) pub.send(UdpStream::Nav, d.data(), d.size());
  const UdpCounters& k = pub.counters(UdpStream::Nav);
  EXPECT_EQ(k.sent + k.would_block + k.failed, n);
  EXPECT_EQ(k.failed, 0);
}

TEST(UdpPublisher, StreamsAreDueOnTheirRateGrid) {
  test::LoopbackReceiver a;
  UdpOutputConfig c = to(a.address(), a.address(), a.address());
  c.nav.rate_hz = 10.0;
  c.status.rate_hz = 1.0;
  UdpPublisher pub(c);
  const std::int64_t ms = 1'000'000;
  EXPECT_TRUE(pub.due(UdpStream::Nav, 1000 * ms));
  EXPECT_FALSE(pub.due(UdpStream::Nav, 1050 * ms));
  EXPECT_TRUE(pub.due(UdpStream::Nav, 1100 * ms));
  EXPECT_TRUE(pub.due(UdpStream::Nav, 1250 * ms));   // late: due once, not twice
  EXPECT_FALSE(pub.due(UdpStream::Nav, 1260 * ms));
  EXPECT_TRUE(pub.due(UdpStream::Nav, 1300 * ms));
  EXPECT_TRUE(pub.due(UdpStream::Status, 1300 * ms));
  EXPECT_FALSE(pub.due(UdpStream::Status, 1999 * ms));
  EXPECT_TRUE(pub.due(UdpStream::Status, 2000 * ms));
}

TEST(UdpPublisher, NewStreamsReplaceTheOldOnes) {
  test::LoopbackReceiver a, b;
  UdpPublisher pub(to(a.address(), a.address(), a.address()));
  const std::int64_t s = 1'000'000'000;
  EXPECT_TRUE(pub.due(UdpStream::Nav, 10 * s));
  UdpOutputConfig c = to(b.address(), b.address(), b.address());
  c.nav.rate_hz = 2.0;
  c.nmea.destinations.clear();
  pub.set_streams(c);
  EXPECT_TRUE(pub.due(UdpStream::Nav, 10 * s)) << "a new rate restarts its grid";
  EXPECT_TRUE(pub.due(UdpStream::Nav, 10 * s + s / 2));
  EXPECT_FALSE(pub.due(UdpStream::Nmea, 11 * s)) << "no destinations: never due";
  EXPECT_EQ(pub.send(UdpStream::Nav, "x", 1), 1);
  EXPECT_EQ(b.receive(), "x");
  EXPECT_EQ(a.receive(50), "");
  EXPECT_EQ(pub.send(UdpStream::Nmea, "y", 1), 0);
}

TEST(UdpPublisher, MulticastOptionsAreSetOnTheSocket) {
  UdpOutputConfig c = to("127.0.0.1:9", "127.0.0.1:9", "127.0.0.1:9");
  c.multicast_ttl = 7;
  c.multicast_loop = false;
  c.multicast_interface = "127.0.0.1";
  UdpPublisher pub(c);
  int ttl = 0;
  socklen_t len = sizeof ttl;
  ASSERT_EQ(getsockopt(pub.fd(), IPPROTO_IP, IP_MULTICAST_TTL, &ttl, &len), 0);
  EXPECT_EQ(ttl, 7);
  unsigned char loop = 1;
  len = sizeof loop;
  ASSERT_EQ(getsockopt(pub.fd(), IPPROTO_IP, IP_MULTICAST_LOOP, &loop, &len), 0);
  EXPECT_EQ(loop, 0);
  in_addr itf{};
  len = sizeof itf;
  ASSERT_EQ(getsockopt(pub.fd(), IPPROTO_IP, IP_MULTICAST_IF, &itf, &len), 0);
  EXPECT_EQ(ntohl(itf.s_addr), INADDR_LOOPBACK);
}

TEST(UdpPublisher, BadDestinationsAndRatesThrowAtStart) {
  UdpOutputConfig c = to("127.0.0.1", "127.0.0.1:1", "127.0.0.1:1");
  EXPECT_THROW(UdpPublisher{c}, std::invalid_argument);
  c = to("127.0.0.1:1", "127.0.0.1:1", "127.0.0.1:1");
  c.status.rate_hz = 0.0;
  EXPECT_THROW(UdpPublisher{c}, std::invalid_argument);
  c.status.rate_hz = 1.0;
  c.multicast_interface = "eth0";
  EXPECT_THROW(UdpPublisher{c}, std::invalid_argument);
}

}  // namespace
}  // namespace navd::daemon
