// Two linked pseudo-terminals made by socat (`socat pty,raw,echo=0,link=A
// pty,raw,echo=0,link=B`), as a null-modem cable: what is written to A is
// read from B and back. stop() kills socat: both ends see EOF/EIO, as when a
// USB adapter is unplugged; start() again makes a new pair at the same links.
#pragma once

#include <sys/types.h>

#include <string>

namespace navd::test {

class SocatPair {
 public:
  SocatPair(std::string a, std::string b);
  ~SocatPair();
  SocatPair(const SocatPair&) = delete;
  SocatPair& operator=(const SocatPair&) = delete;

  /// Starts socat and waits until both links exist (throws after 5 s).
  void start();
  void stop();
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

 private:
  std::string a_, b_;
  pid_t pid_ = -1;
};

}  // namespace navd::test
