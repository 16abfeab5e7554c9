#!/usr/bin/env python3
"""Writes the GPS captures of this folder and, beside each, the JSON lines
`navtool decode` must print for it (tests/gps/capture_test.cpp).

The packets are built here from the protocol descriptions (struct offsets,
zlib CRC, XOR and Fletcher checksums) and the expected values are computed
here, independently of navd's encoders and decoders.
Run: python3 make_captures.py   (from this folder)
"""
import calendar
import math
import random
import struct
import zlib

LEAP = 18
GPS_EPOCH_UNIX = 315964800
KNOT = 1852.0 / 3600.0
FIX = {0: "none", 1: "single", 2: "differential", 4: "rtk_fixed", 5: "rtk_float"}


def nmea(body, end="\r\n"):
    ck = 0
    for c in body:
        ck ^= ord(c)
    return ("$%s*%02X%s" % (body, ck, end)).encode()


def ubx(cls, mid, payload):
    a = b = 0
    for x in bytes([cls, mid]) + struct.pack("<H", len(payload)) + payload:
        a = (a + x) & 255
        b = (b + a) & 255
    return b"\xb5\x62" + bytes([cls, mid]) + struct.pack("<H", len(payload)) + payload + bytes([a, b])


def novatel(msg_id, week, ms, body):
    header = b"\xaa\x44\x12\x1c" + struct.pack("<HBBHHBBHIIHH", msg_id, 0, 0x20, len(body), 0, 0,
                                               180, week, ms, 0, 0, 0)
    data = header + body
    return data + struct.pack("<I", (~zlib.crc32(data, 0xFFFFFFFF)) & 0xFFFFFFFF)


def iso(unix_ms):
    s, ms = divmod(unix_ms, 1000)
    return "%s.%03dZ" % (__import__("time").strftime("%Y-%m-%dT%H:%M:%S", __import__("time").gmtime(s)), ms)


def tpv(protocol, gps_ms, fix, lat, lon, hae=None, msl=None, vel=None, vd=None, nsat=None,
        hdop=None, vdop=None, pdop=None, sig=None, sigv=None):
    unix_ms = gps_ms + (GPS_EPOCH_UNIX - LEAP) * 1000
    s = '{"class":"TPV","protocol":"%s","time":"%s"' % (protocol, iso(unix_ms))
    s += ',"gpsWeek":%d,"gpsTow":%.3f,"leapSeconds":%d' % (gps_ms // 604800000,
                                                           (gps_ms % 604800000) / 1000.0, LEAP)
    s += ',"fix":"%s","lat":%.9f,"lon":%.9f' % (fix, lat, lon)
    s += ',"altHAE":%.3f' % hae if hae is not None else ',"altHAE":null'
    if msl is not None: s += ',"altMSL":%.3f' % msl
    if vel is not None: s += ',"velN":%.3f,"velE":%.3f,"speed":%.3f' % (vel + (math.hypot(*vel),))
    if vd is not None: s += ',"velD":%.3f' % vd
    if nsat is not None: s += ',"nSat":%d' % nsat
    if hdop is not None: s += ',"hdop":%.2f' % hdop
    if vdop is not None: s += ',"vdop":%.2f' % vdop
    if pdop is not None: s += ',"pdop":%.2f' % pdop
    if sig is not None: s += ',"sigN":%.3f,"sigE":%.3f,"sigD":%.3f' % sig
    if sigv is not None: s += ',"sigV":%.3f' % sigv
    return s + "}\n"


def gps_ms_of_utc(y, mo, d, tod_ms):
    return (calendar.timegm((y, mo, d, 0, 0, 0)) - GPS_EPOCH_UNIX + LEAP) * 1000 + tod_ms


# --- NMEA: a survey receiver at 1 Hz, capture starting mid-sentence, one
# corrupted GST, a GSA per cycle.
def nmea_capture():
    out, exp = b"", ""
    out += b"8,M,-17.000,M,,*5C\r\n"  # the tail of a sentence before the capture began
    lat_min, lon_min = 7.0017737, 2.3291611
    for k in range(3):
        tod = "1443%02d.00" % (26 + k)
        tod_ms = (14 * 3600 + 43 * 60 + 26 + k) * 1000
        lm, om = lat_min + 0.0000123 * k, lon_min - 0.0000456 * k
        msl, sep = 1097.361 + 0.01 * k, -17.012
        gga = "GPGGA,%s,51%010.7f,N,114%010.7f,W,4,%02d,0.7,%.3f,M,%.3f,M,1.0,0131" % (
            tod, lm, om, 17, msl, sep)
        spd, crs = 0.080 + 0.5 * k, 323.3 - 10 * k
        rmc = "GPRMC,%s,A,51%010.7f,N,114%010.7f,W,%.3f,%.1f,210307,0.0,E,R" % (tod, lm, om, spd, crs)
        gsa = "GPGSA,M,3,02,05,10,12,15,18,21,24,25,29,31,,1.6,0.7,1.4"
        gst = "GPGST,%s,0.45,0.012,0.009,31.2,0.011,0.010,0.021" % tod
        zda = "GPZDA,%s,21,03,2007,00,00" % tod
        s = nmea(gga) + nmea(rmc) + nmea(gsa) + nmea(gst) + nmea(zda)
        if k == 1:  # a bit flipped in the GST: checksum error, the epoch has no sigmas
            g = nmea(gst)
            i = g.index(b"0.011")
            g = g[:i] + b"0.013" + g[i + 5:]
            s = nmea(gga) + nmea(rmc) + nmea(gsa) + g + nmea(zda)
        out += s
        lat = 51 + lm / 60
        lon = -(114 + om / 60)
        c = math.radians(crs)
        v = (spd * KNOT * math.cos(c), spd * KNOT * math.sin(c))
        exp += tpv("nmea", gps_ms_of_utc(2007, 3, 21, tod_ms), "rtk_fixed", lat, lon, msl + sep,
                   msl, v, None, 17, 0.7, 1.4, 1.6,
                   None if k == 1 else (0.011, 0.010, 0.021))
    return out, exp


# --- UBX NAV-PVT at 5 Hz with leading garbage and a MON-VER poll between.
def pvt(itow, y, mo, d, h, mi, s, nano, fix_type, flags, nsv, lon, lat, hgt, hmsl, hacc, vacc,
        vn, ve, vd, sacc, pdop):
    p = struct.pack("<IHBBBBBBIiBBBBiiiiIIiiiiiIIH", itow, y, mo, d, h, mi, s, 0x07, 25, nano,
                    fix_type, flags, 0, nsv, lon, lat, hgt, hmsl, hacc, vacc, vn, ve, vd,
                    int(math.hypot(vn, ve)), 0, sacc, 0, pdop)
    return ubx(0x01, 0x07, p + bytes(92 - len(p)))


def ubx_capture():
    out, exp = bytes(random.Random(1).randrange(256) for _ in range(37)), ""
    week = 2449
    for k in range(4):
        itow = 295248000 + 200 * k  # 2026-12-13 10:00:30 + k*0.2 s UTC (Sunday = day 0)
        gps_ms = week * 604800000 + itow
        unix_ms = gps_ms + (GPS_EPOCH_UNIX - LEAP) * 1000
        t = __import__("time").gmtime(unix_ms // 1000)
        lon, lat = -1140383250 + 17 * k, 511163590 - 23 * k
        hgt, hmsl = 1063817 + 5 * k, 1080829 + 5 * k
        vn, ve, vd = 1234 + k, -2345, 56
        flags = 0x01 | 0x02 | (1 << 6 if k < 2 else 2 << 6)
        out += pvt(itow, t.tm_year, t.tm_mon, t.tm_mday, t.tm_hour, t.tm_min, t.tm_sec,
                   (unix_ms % 1000) * 1000000, 3, flags, 21, lon, lat, hgt, hmsl, 141, 230,
                   vn, ve, vd, 35, 118)
        if k == 1:
            out += bytes([0xB5, 0x62, 0x0A, 0x04, 0x00, 0x00, 0x0E, 0x34])
        s = 0.141 / math.sqrt(2)
        exp += tpv("ubx", gps_ms, "rtk_float" if k < 2 else "rtk_fixed", lat * 1e-7, lon * 1e-7,
                   hgt / 1e3, hmsl / 1e3, (vn / 1e3, ve / 1e3), vd / 1e3, 21, None, None, 1.18,
                   (s, s, 0.230), 0.035)
    return out, exp


# --- NovAtel BESTXYZB at 10 Hz.
A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)


def geodetic(x, y, z):
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1 - E2))
    for _ in range(20):
        n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
        h = p / math.cos(lat) - n
        lat = math.atan2(z, p * (1 - E2 * n / (n + h)))
    n = A / math.sqrt(1 - E2 * math.sin(lat) ** 2)
    return lat, lon, p / math.cos(lat) - n


def c_e_n(lat, lon):  # rows: north, east, down in ECEF
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return [(-sl * co, -sl * so, cl), (-so, co, 0.0), (-cl * co, -cl * so, -sl)]


def novatel_capture():
    out, exp = b"", ""
    for k in range(3):
        week, ms = 2449, 295248000 + 100 * k
        r = (-1634531.5683 + 0.01 * k, -3664618.0326, 4942496.3270 - 0.02 * k)
        sr = (0.0099, 0.0219, 0.0115)
        v = (0.0011, -0.0049 + 0.001 * k, -0.0001)
        sv = (0.0199, 0.0439, 0.0230)
        body = struct.pack("<II3d3fII3d3f4sfffBBBBBBBB", 0, 50, *r, *sr, 0, 50, *v, *sv, b"AAAA",
                           0.25, 1.0, 0.0, 12, 11, 11, 11, 0, 1, 0, 0x33)
        out += novatel(241, week, ms, body)
        lat, lon, h = geodetic(*r)
        C = c_e_n(lat, lon)
        srf = [struct.unpack("<f", struct.pack("<f", s))[0] for s in sr]
        svf = [struct.unpack("<f", struct.pack("<f", s))[0] for s in sv]
        sig = tuple(math.sqrt(sum(C[i][j] ** 2 * srf[j] ** 2 for j in range(3))) for i in range(3))
        vn = [sum(C[i][j] * v[j] for j in range(3)) for i in range(3)]
        exp += tpv("novatel", week * 604800000 + ms, "rtk_fixed", math.degrees(lat),
                   math.degrees(lon), h, None, (vn[0], vn[1]), vn[2], 11, sig=sig,
                   sigv=math.sqrt(sum(s * s for s in svf) / 3))
    return out, exp


def write(name, data, expected):
    open(name, "wb").write(data)
    open(name + ".json", "w").write(expected)


if __name__ == "__main__":
    n, ne = nmea_capture()
    u, ue = ubx_capture()
    v, ve = novatel_capture()
    write("nmea_survey.nmea", n, ne)
    write("ubx_navpvt.ubx", u, ue)
    write("novatel_bestxyzb.gps", v, ve)
    # Interleaved on one line: an NMEA epoch, binary packets (the receiver
    # switched: the open NMEA epoch is handed on, not the same instant), then
    # NMEA again, long after the binary instants (switched back: handed on);
    # --protocol nmea keeps only the NMEA ones.
    first_nmea_cycle = n[: n.index(b"$GPGGA", 30)]
    ne_first = ne.splitlines(True)[0]
    write("mixed.bin", first_nmea_cycle + u + b"\x00garbage\xff" + v + n, ne_first + ue + ve + ne)
    open("mixed.bin.nmea.json", "w").write(ne)
