// Prints how long one read of the ADC ring (120 input registers, function 4)
// takes through ModbusClient over RTU across a socat pty pair and over TCP on
// 127.0.0.1, each against a libmodbus server thread. A pty moves bytes at
// memory speed whatever the baud rate, so the RTU figure is libmodbus's and
// the kernel's overhead only; docs/transports.md adds the wire time.
// Usage: transport_timing [reads]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "drivers/transport/clock.h"
#include "drivers/transport/modbus_client.h"
#include "tests/transport/adc_registers.h"
#include "tests/transport/modbus_server.h"
#include "tests/transport/socat_pair.h"
#include "tests/support/temp_dir.h"

namespace {

using namespace navd;

class NullSink : public drv::RecordSink {
 public:
  void record(const drv::RawRecord&) override {}
};

void measure(const char* what, drv::ModbusClient& client, int reads) {
  std::vector<double> us;
  std::uint16_t regs[125];
  for (int i = 0; i < reads; ++i) {
    const std::int64_t t0 = drv::monotonic_ns();
    if (client.read_input_registers(test::kAdcRingAddress, test::kAdcRingCount, regs) !=
        drv::ReadResult::Ok) {
      std::printf("%s: read failed: %s\n", what, client.last_error().c_str());
      return;
    }
    us.push_back(static_cast<double>(drv::monotonic_ns() - t0) * 1e-3);
  }
  std::sort(us.begin(), us.end());
  double sum = 0;
  for (double u : us) sum += u;
  std::printf("%-28s reads %5d  mean %8.1f us  median %8.1f us  p99 %8.1f us  min %8.1f us\n",
              what, reads, sum / reads, us[us.size() / 2], us[us.size() * 99 / 100], us.front());
}

}  // namespace

int main(int argc, char** argv) {
  const int reads = argc > 1 ? std::atoi(argv[1]) : 2000;
  const auto map = test::adc_register_map(0x0001e240, 1006);
  NullSink sink;

  test::TempDir dir;
  test::SocatPair pair(dir.file("a"), dir.file("b"));
  pair.start();
  test::ModbusServerConfig sc;
  sc.tcp = false;
  sc.device = pair.b();
  test::ModbusServer rtu_server(sc, map, {0});
  rtu_server.start();
  drv::ModbusConfig rc;
  rc.link = drv::ModbusRtuLink{pair.a(), {115200}};
  drv::ModbusClient rtu(rc, sink);
  rtu.open();
  measure("RTU 115200 8N1, socat pty", rtu, reads);

  test::ModbusServer tcp_server({}, map, {0});
  tcp_server.start();
  drv::ModbusConfig tc;
  tc.link = drv::ModbusTcpLink{"127.0.0.1", tcp_server.port()};
  drv::ModbusClient tcp(tc, sink);
  tcp.open();
  measure("TCP 127.0.0.1", tcp, reads);
  return 0;
}
