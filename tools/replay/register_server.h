// A recorded Modbus device (the ADC card, a fluxgate's ADC module) served by
// libmodbus: each recorded register block (what a read returned on the
// vehicle) is written into the server's register image when its recorded
// moment comes, and every read a client makes is answered from the image as
// it is then, i.e. with the registers as they were at that moment of the
// recording. A read of registers that no block has given yet (the ring
// before the recording's first read) is answered with exception 6, server
// busy, as a device still starting up would: zeros would decode as scans.
// TCP on 127.0.0.1 (any number of clients), or RTU over a pty whose
// slave a navd config names (openpty: no socat needed).
//
// No thread: the replay's one loop polls the server's descriptors together
// with its timer (poll_fds, serve), so a block and the reads around it are
// ordered exactly as their times say.
#pragma once

#include <poll.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tools/replay/output.h"
#include "tools/replay/pty_link.h"

struct _modbus;
struct _modbus_mapping_t;

namespace navd::replay {

struct RegisterTarget {
  bool tcp = true;
  int port = 0;         // tcp: 0 takes a free port (port() tells which)
  std::string symlink;  // rtu: a path to the pty's slave (empty: none)
  int unit = 1;         // rtu: requests to other units are not answered
};

class RegisterServer final : public Output {
 public:
  /// Listens (TCP) or creates the pty (RTU); throws std::runtime_error
  /// "modbus tcp 127.0.0.1:1502: listen: Address already in use".
  explicit RegisterServer(const RegisterTarget& target);
  ~RegisterServer() override;
  RegisterServer(const RegisterServer&) = delete;
  RegisterServer& operator=(const RegisterServer&) = delete;

  /// A ModbusRegisters record: its registers go into the image (input
  /// registers for function 4, holding for 3).
  bool play(const drv::RawRecord& r) override;
  /// Sets input registers before the first block (e.g. the card's serial
  /// number, which a recording need not contain).
  void seed_input(int address, const std::uint16_t* regs, int count);

  /// Appends the descriptors to wait on (POLLIN).
  void poll_fds(std::vector<pollfd>& out) const;
  /// Handles what poll found on one of them; false when the fd is not this server's.
  bool serve(const pollfd& p);

  int port() const { return port_; }
  /// RTU: the path a navd config names.
  const std::string& rtu_path() const;
  std::string endpoint() const override;
  /// blocks, requests, busy (answered with exception 6), clients (TCP
  /// connections accepted), bad_requests.
  void visit_counters(const drv::CounterVisitor& v) const override;

 private:
  void answer(int fd);
  // Whether every register a read asks for has been recorded or seeded.
  bool known(const std::uint8_t* query) const;
  void mark_known(std::vector<bool>& table, int address, int count);
  void drop_client(int fd);

  RegisterTarget target_;
  _modbus* ctx_ = nullptr;
  _modbus_mapping_t* map_ = nullptr;
  std::unique_ptr<PtyLink> pty_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::vector<int> clients_;
  std::vector<bool> known_input_, known_holding_;
  std::uint64_t blocks_ = 0, requests_ = 0, busy_ = 0, accepted_ = 0, bad_requests_ = 0;
};

}  // namespace navd::replay
