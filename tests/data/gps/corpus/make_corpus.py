#!/usr/bin/env python3
"""Writes the regression corpus of this folder: hand-built receiver captures,
one or more per cause of issue 11, with sentences and frames laid out as the
protocol documents define them (NMEA 0183 v4.11 GGA GLL GNS RMC VTG ZDA;
u-blox 8 / M8 Receiver Description NAV-PVT, NAV-SOL, NAV-POSLLH,
NAV-TIMEGPS, NAV-TIMEUTC, HNR-PVT). Beside each capture, `<capture>.chk` is
what `navtool decode` printed for it when last reviewed: written by
scripts/regen-gps-expected, checked by ctest (tests/gps/corpus_check.cmake).

Run: python3 make_corpus.py   (from this folder)
"""
import calendar
import math
import os
import struct
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from make_captures import nmea, ubx  # noqa: E402  (the shared framing)

KNOT = 1852.0 / 3600.0
GPS_EPOCH_UNIX = 315964800



def hhmmss(tod_s):
    tod_s %= 86400
    h, r = divmod(tod_s, 3600)
    m, s = divmod(r, 60)
    return "%02d%02d%05.2f" % (h, m, s)


def ddmm(deg, lat):
    a = abs(deg)
    d = int(a)
    m = (a - d) * 60
    hemi = ("N" if deg >= 0 else "S") if lat else ("E" if deg >= 0 else "W")
    return ("%02d%010.7f,%s" if lat else "%03d%010.7f,%s") % (d, m, hemi)


class Track:
    """A car driving north-east at 12 m/s near Munich, 1 Hz unless told."""

    def __init__(self, lat=48.1173, lon=11.5167, msl=519.4, sep=47.6):
        self.lat0, self.lon0, self.msl, self.sep = lat, lon, msl, sep
        self.vn, self.ve = 8.0, 9.0

    def at(self, k):
        return (self.lat0 + self.vn * k / 111132.0,
                self.lon0 + self.ve * k / (111320.0 * math.cos(math.radians(self.lat0))))

    def speed_course(self):
        return math.hypot(self.vn, self.ve) / KNOT, math.degrees(math.atan2(self.ve, self.vn)) % 360


def gga(tr, k, tod, q=1, sep=True, talker="GP"):
    lat, lon = tr.at(k)
    return "%sGGA,%s,%s,%s,%d,09,0.9,%.3f,M,%s,M,," % (
        talker, hhmmss(tod), ddmm(lat, True), ddmm(lon, False), q, tr.msl,
        "%.3f" % tr.sep if sep else "")


def rmc(tr, k, tod, date, course=True, mode="A"):
    lat, lon = tr.at(k)
    kn, crs = tr.speed_course()
    return "GPRMC,%s,A,%s,%s,%.3f,%s,%s,,,%s" % (
        hhmmss(tod), ddmm(lat, True), ddmm(lon, False), kn, "%.2f" % crs if course else "",
        date, mode)


def gll(tr, k, tod):
    lat, lon = tr.at(k)
    return "GPGLL,%s,%s,%s,A,A" % (ddmm(lat, True), ddmm(lon, False), hhmmss(tod))


def gns(tr, k, tod, modes="AA"):
    lat, lon = tr.at(k)
    return "GNGNS,%s,%s,%s,%s,14,0.8,%.3f,%.3f,,,S" % (
        hhmmss(tod), ddmm(lat, True), ddmm(lon, False), modes, tr.msl, tr.sep)


def vtg(tr):
    kn, crs = tr.speed_course()
    return "GPVTG,%.2f,T,,M,%.3f,N,%.3f,K,A" % (crs, kn, kn * 1.852)


def zda(tod, y, mo, d):
    return "GPZDA,%s,%02d,%02d,%04d,00,00" % (hhmmss(tod), d, mo, y)


DATE = (2026, 6, 11)
DDMMYY = "110626"


def write(name, data):
    open(name, "wb").write(data)


# --- NMEA -------------------------------------------------------------------

def gll_only():
    """A receiver printing GLL (no GGA), VTG and ZDA."""
    tr, out = Track(), b""
    for k in range(5):
        tod = 36000 + k
        out += nmea(gll(tr, k, tod)) + nmea(vtg(tr)) + nmea(zda(tod, *DATE))
    return out


def gll_odd_seconds():
    """GGA RMC VTG at the even seconds, GLL VTG at the odd ones; the course
    turns by 90 degrees at the odd seconds, so a VTG merged into the wrong
    epoch shows."""
    tr, out = Track(), b""
    for k in range(6):
        tod = 36000 + k
        if k % 2 == 0:
            tr.vn, tr.ve = 8.0, 9.0
            out += nmea(gga(tr, k, tod)) + nmea(rmc(tr, k, tod, DDMMYY)) + nmea(vtg(tr))
        else:
            tr.vn, tr.ve = -9.0, 8.0
            out += nmea(gll(tr, k, tod)) + nmea(vtg(tr))
    return out


def zda_end_of_cycle():
    """5 Hz GGA, a ZDA after every fifth; the capture begins at .2 s, so the
    first cycle has no ZDA."""
    tr, out = Track(), b""
    for k in range(1, 16):
        tod = 36000 + k * 0.2
        out += nmea(gga(tr, k * 0.2, tod))
        if k % 5 == 0:
            out += nmea(zda(tod, *DATE))
    return out


def rmc_late():
    """The RMC of each second comes after the next second's GGA."""
    tr, out = Track(), b""
    for k in range(41):
        tod = 36000 + k
        out += nmea(gga(tr, k, tod))
        if k > 0:
            out += nmea(rmc(tr, k - 1, tod - 1, DDMMYY))
    return out + nmea(rmc(tr, 40, 36040, DDMMYY))


def cr_cr_lf():
    """Every line ends in CR CR LF."""
    tr, out = Track(), b""
    for k in range(3):
        tod = 36000 + k
        out += nmea(gga(tr, k, tod), "\r\r\n") + nmea(rmc(tr, k, tod, DDMMYY), "\r\r\n")
    return out


def dates_before_first_rmc():
    """GGA only for four seconds, then GGA and RMC: the first four are dated
    by the first RMC."""
    tr, out = Track(), b""
    for k in range(7):
        tod = 36000 + k
        out += nmea(gga(tr, k, tod))
        if k >= 4:
            out += nmea(rmc(tr, k, tod, DDMMYY))
    return out


def midnight_rollover():
    """A ZDA at 23:59:58, then GGA only across midnight; and a GGA-only
    stream held over midnight until a ZDA after it dates it backwards."""
    tr, out = Track(), b""
    out += nmea(gga(tr, 0, 86398)) + nmea(zda(86398, 2026, 12, 31))
    for k in range(1, 5):
        out += nmea(gga(tr, k, 86398 + k))
    return out


def backward_step():
    """A first stream ending at 10:52 (dated by ZDA), then a second one,
    GGA only, at 10:00 until its first RMC (of another day) dates it: a
    52-minute step back is no midnight, and the first stream's date is not
    the second's."""
    tr, out = Track(), b""
    for k in range(3):
        tod = 39120 + k
        out += nmea(gga(tr, k, tod)) + nmea(zda(tod, *DATE))
    for k in range(4):
        tod = 36000 + k
        out += nmea(gga(tr, k, tod))
        if k == 3:
            out += nmea(rmc(tr, k, tod, "150626"))
    return out


def empty_geoid_separation():
    """GGA with the geoid separation empty: the height above the ellipsoid
    is unknown, not the MSL altitude."""
    tr, out = Track(), b""
    for k in range(3):
        tod = 36000 + k
        out += nmea(gga(tr, k, tod, sep=False)) + nmea(rmc(tr, k, tod, DDMMYY))
    return out


def speed_without_course():
    """RMC with a speed and an empty course (a receiver that gives no course
    at low speed): the speed is kept."""
    tr, out = Track(), b""
    tr.vn, tr.ve = 0.3, 0.4
    for k in range(3):
        tod = 36000 + k
        out += nmea(gga(tr, k, tod)) + nmea(rmc(tr, k, tod, DDMMYY, course=False))
    return out


def fix_classes_nmea():
    """GGA qualities 6 (dead reckoning), 7 (manual), 8 (simulator), and GNS
    with the modes of two constellations."""
    tr, out = Track(), b""
    for k, q in enumerate((6, 7, 8)):
        tod = 36000 + k
        mode = {6: "E", 7: "M", 8: "S"}[q]
        out += nmea(gga(tr, k, tod, q=q)) + nmea(rmc(tr, k, tod, DDMMYY, mode=mode))
    for k in range(3, 5):
        tod = 36000 + k
        out += nmea(gns(tr, k, tod, "DA")) + nmea(zda(tod, *DATE))
    return out


# --- UBX --------------------------------------------------------------------

def gps_of_utc(y, mo, d, tod_s, leap):
    t = calendar.timegm((y, mo, d, 0, 0, 0)) - GPS_EPOCH_UNIX + leap + tod_s
    return int(t // 604800), int(round((t % 604800) * 1000))


def utc_fields(y, mo, d, tod_s):
    t = calendar.timegm((y, mo, d, 0, 0, 0)) + tod_s
    g = __import__("time").gmtime(int(t))
    return g.tm_year, g.tm_mon, g.tm_mday, g.tm_hour, g.tm_min, g.tm_sec, int(round((t % 1) * 1e9))


def nav_pvt(tr, k, date, tod_s, leap, fix_type=3, flags=0x01, valid=0x07):
    week, itow = gps_of_utc(*date, tod_s, leap)
    y, mo, d, h, mi, s, nano = utc_fields(*date, tod_s)
    lat, lon = tr.at(k)
    p = struct.pack("<IHBBBBBBIiBBBBiiiiIIiiiiiIIH", itow, y, mo, d, h, mi, s, valid, 30, nano,
                    fix_type, flags, 0, 14, round(lon * 1e7), round(lat * 1e7),
                    round((tr.msl + tr.sep) * 1e3), round(tr.msl * 1e3), 1400, 2100,
                    round(tr.vn * 1e3), round(tr.ve * 1e3), -20,
                    round(math.hypot(tr.vn, tr.ve) * 1e3), 0, 150, 0, 120)
    return ubx(0x01, 0x07, p + bytes(92 - len(p)))


def hnr_pvt(tr, k, date, tod_s, leap):
    week, itow = gps_of_utc(*date, tod_s, leap)
    y, mo, d, h, mi, s, nano = utc_fields(*date, tod_s)
    lat, lon = tr.at(k)
    gs = math.hypot(tr.vn, tr.ve)
    head = math.degrees(math.atan2(tr.ve, tr.vn)) % 360
    p = struct.pack("<IHBBBBBBiBBBBiiiiiiiiIIII", itow, y, mo, d, h, mi, s, 0x07, nano, 3, 0x0D,
                    0, 0, round(lon * 1e7), round(lat * 1e7), round((tr.msl + tr.sep) * 1e3),
                    round(tr.msl * 1e3), round(gs * 1e3), round(gs * 1e3), round(head * 1e5),
                    round(head * 1e5), 1400, 2100, 150, 50000)
    return ubx(0x28, 0x00, p + bytes(72 - len(p)))


def nav_posllh(tr, k, itow):
    lat, lon = tr.at(k)
    p = struct.pack("<IiiiiII", itow, round(lon * 1e7), round(lat * 1e7),
                    round((tr.msl + tr.sep) * 1e3), round(tr.msl * 1e3), 2500, 3800)
    return ubx(0x01, 0x02, p)


def nav_sol(tr, k, week, itow):
    lat, lon = tr.at(k)
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    la, lo, h = math.radians(lat), math.radians(lon), tr.msl + tr.sep
    n = a / math.sqrt(1 - e2 * math.sin(la) ** 2)
    r = ((n + h) * math.cos(la) * math.cos(lo), (n + h) * math.cos(la) * math.sin(lo),
         (n * (1 - e2) + h) * math.sin(la))
    sl, cl, so, co = math.sin(la), math.cos(la), math.sin(lo), math.cos(lo)
    v = (-sl * co * tr.vn - so * tr.ve, -sl * so * tr.vn + co * tr.ve, cl * tr.vn)
    p = struct.pack("<IihBBiiiIiiiIHBBI", itow, 0, week, 3, 0x0D, *(round(x * 100) for x in r), 320,
                    *(round(x * 100) for x in v), 25, 140, 0, 12, 0)
    return ubx(0x01, 0x06, p)


def nav_timegps(week, itow, leap, valid=0x07):
    return ubx(0x01, 0x20, struct.pack("<IihbBI", itow, 0, week, leap, valid, 25))


def nav_timeutc(date, tod_s, itow, valid=0x07):
    y, mo, d, h, mi, s, nano = utc_fields(*date, tod_s)
    return ubx(0x01, 0x21, struct.pack("<IIiHBBBBBB", itow, 25, nano, y, mo, d, h, mi, s, valid))


def hnr_between_pvt():
    """NAV-PVT at 1 Hz, HNR-PVT at 5 Hz (also at the whole seconds)."""
    tr, out = Track(), b""
    for k in range(11):
        t = 36000 + k * 0.2
        if k % 5 == 0:
            out += nav_pvt(tr, k * 0.2, DATE, t, 18)
        out += hnr_pvt(tr, k * 0.2, DATE, t, 18)
    return out


def navsol_and_navpvt():
    """NAV-SOL and NAV-PVT of each iTOW: one epoch each."""
    tr, out = Track(), b""
    for k in range(4):
        t = 36000 + k
        week, itow = gps_of_utc(*DATE, t, 18)
        out += nav_sol(tr, k, week, itow) + nav_pvt(tr, k, DATE, t, 18)
    return out


def timing_receiver_timegps():
    """A timing receiver: NAV-POSLLH and NAV-TIMEGPS, no NAV-PVT; its leap
    second count (17, in 2016) is the receiver's, and changes to 18 at the
    end of 2016-12-31 (the leap-second change)."""
    tr, out = Track(), b""
    for k in range(5):
        leap = 17 if k < 3 else 18
        tod = 86397 + k  # 23:59:57 .. then 00:00:00 after the inserted second
        week, itow = gps_of_utc(2016, 12, 31, tod if k < 3 else tod - 1, 17 if k < 3 else 18)
        out += nav_posllh(tr, k, itow) + nav_timegps(week, itow, leap)
    return out


def timing_receiver_timeutc():
    """An older receiver (2014, 16 leap seconds) with NAV-POSLLH and
    NAV-TIMEUTC: week and leap seconds from its UTC time."""
    tr, out = Track(), b""
    for k in range(3):
        tod = 36000 + k
        week, itow = gps_of_utc(2014, 3, 5, tod, 16)
        out += nav_timeutc((2014, 3, 5), tod, itow) + nav_posllh(tr, k, itow)
    return out


def fix_classes_ubx():
    """NAV-PVT: 3-D without gnssFixOK, 2-D without it, dead reckoning only,
    time only."""
    tr, out = Track(), b""
    for k, (ft, fl) in enumerate(((3, 0x00), (2, 0x00), (1, 0x00), (5, 0x01))):
        out += nav_pvt(tr, k, DATE, 36000 + k, 18, fix_type=ft, flags=fl)
    return out


def ubx_to_nmea():
    """NAV-PVT at 1 Hz, then the receiver is switched to NMEA output."""
    tr, out = Track(), b""
    for k in range(3):
        out += nav_pvt(tr, k, DATE, 36000 + k, 18)
    for k in range(3, 7):
        tod = 36000 + k
        out += nmea(gga(tr, k, tod)) + nmea(rmc(tr, k, tod, DDMMYY))
    return out


def false_headers():
    """Repeated UBX headers announcing the longest payload, then NAV-PVT."""
    tr = Track()
    junk = bytes([0xB5, 0x62, 0x01, 0x07, 0xF8, 0x0F]) * 800
    return junk + nav_pvt(tr, 0, DATE, 36000, 18) + junk + nav_pvt(tr, 1, DATE, 36001, 18)


CAPTURES = {
    "gll_only.nmea": gll_only,
    "gll_odd_seconds.nmea": gll_odd_seconds,
    "zda_end_of_cycle.nmea": zda_end_of_cycle,
    "rmc_late.nmea": rmc_late,
    "cr_cr_lf.nmea": cr_cr_lf,
    "dates_before_first_rmc.nmea": dates_before_first_rmc,
    "midnight_rollover.nmea": midnight_rollover,
    "backward_step.nmea": backward_step,
    "empty_geoid_separation.nmea": empty_geoid_separation,
    "speed_without_course.nmea": speed_without_course,
    "fix_classes.nmea": fix_classes_nmea,
    "hnr_between_pvt.ubx": hnr_between_pvt,
    "navsol_and_navpvt.ubx": navsol_and_navpvt,
    "timing_timegps_leap_change.ubx": timing_receiver_timegps,
    "timing_timeutc.ubx": timing_receiver_timeutc,
    "fix_classes.ubx": fix_classes_ubx,
    "ubx_to_nmea.bin": ubx_to_nmea,
    "false_headers.ubx": false_headers,
}

if __name__ == "__main__":
    for name, make in CAPTURES.items():
        write(name, make())
