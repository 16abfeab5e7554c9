// The [output.udp] sections of the schema (docs/config.md): the UDP streams'
// destinations and rates and the multicast settings. Part of visit_schema
// (config_schema.h); internal to navconfig. The destinations and the
// talker are checked after reading (finish_outputs, output_checks.h).
#pragma once

#include "config/schema_types.h"

namespace navd::config_detail {

template <class V, class Stream>
void visit_udp_stream(V& v, Stream& s) {
  v.text_list("destinations", s.destinations, "[\"a.b.c.d:port\", ...]; [] turns the stream off");
  v.number("rate_hz", s.rate_hz, kSI, Range::Positive, "datagrams per second");
}

template <class V, class Config>
void visit_outputs(V& v, Config& c) {
  auto& u = c.output.udp;
  v.section("output.udp", "UDP publishing (docs/status.md); IPv4, send only");
  v.integer("multicast_ttl", u.multicast_ttl, 0, 255, "hops of multicast datagrams");
  v.flag("multicast_loop", u.multicast_loop, "deliver multicast to listeners on this host too");
  v.text("multicast_interface", u.multicast_interface,
         "IPv4 address of the multicast interface; empty: the route's");
  v.text("device", u.device, "the \"device\" of the JSON datagrams");
  v.text("nmea_talker", u.nmea_talker, "two upper-case letters: GN, GP, IN, ...");
  v.section("output.udp.nav", "NAV JSON datagrams: the solution");
  visit_udp_stream(v, u.nav);
  v.section("output.udp.status", "STATUS JSON datagrams: sensors, queues, filter, recorder");
  visit_udp_stream(v, u.status);
  v.section("output.udp.nmea", "NMEA 0183 sentences: GGA RMC VTG HDT GST");
  visit_udp_stream(v, u.nmea);
}

}  // namespace navd::config_detail
