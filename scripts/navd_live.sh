# Sourced by scripts/demo and scripts/figures: navd live on a simulated drive
# played in real time. navtool replay plays the first SECONDS of OUT/raw.navlog
# (a `navtool sim` output) onto real interfaces: the GPS receiver's and the
# fluxgate's bytes on ptys, the ADC card as a Modbus TCP server on 127.0.0.1.
# navd runs live against them (after the command prefix given, e.g.
# /usr/bin/time -v), navtool mon shows its NAV and STATUS datagrams (a summary
# line every 10 s when stdout is not a terminal) and writes the NAV ones to
# OUT/live/nav.csv on the recording's clock, for navtool eval. The replay
# stops by itself at the end; then navd gets SIGTERM, then mon. Every wait
# has a timeout and no child outlives the caller. Sets navd_pid.
#
#   navd_live OUT SECONDS [NAVD PREFIX...]
navd_live() {
  local out=$1 live_s=$2
  shift 2
  local live navtool=build/tools/navtool
  rm -rf "$out/live"
  mkdir -p "$out/live"
  live=$(cd "$out/live" && pwd)
  pids=()
  trap navd_live_cleanup EXIT
  $navtool log cut "$out/raw.navlog" --to-s "$live_s" --out "$live/raw.navlog" >/dev/null
  $navtool replay "$live/raw.navlog" --gps-pty "$live/gps" --mag-pty "$live/mag" --imu-tcp 0 --delay 2 \
    >"$live/replay.txt" 2>"$live/replay.err" &
  local replay_pid=$!
  pids+=("$replay_pid")
  local i
  for ((i = 0; i < 100; i++)); do
    grep -q '^clock: ' "$live/replay.txt" && break
    sleep 0.1
  done
  grep -q '^clock: ' "$live/replay.txt" || { echo "navtool replay did not start: $live/replay.err" >&2; return 1; }
  local imu_port offset port
  imu_port=$(sed -n 's/^stream 0 (imu): modbus tcp 127\.0\.0\.1:\([0-9]*\)$/\1/p' "$live/replay.txt")
  # "clock: recording time T s plays at monotonic M s, speed 1": navd's
  # solution at monotonic m is of recording time m - (M - T), the truth's.
  offset=$(awk '/^clock: /{printf "%.9f", $9 - $4}' "$live/replay.txt")
  # The recording's config on the replay's endpoints: loopback only (the
  # simulated config names the vehicle's network), the ptys, no GPIO lines
  # (the replay plays no edges), the outputs on ports of this run's own; the
  # card polled at 203 Hz (NAVD_CARD_POLL_HZ), not at the recorded 66.67 Hz,
  # which would lock to the phase of the replay's register updates
  # (docs/replay.md).
  port=$((20000 + RANDOM % 20000))
  # NAVD_RT_PRIORITY=P: the vehicle's real-time settings (docs/daemon.md):
  # memory locked, the filter thread at SCHED_FIFO P, the driver threads one
  # above it, so that a sample is read as soon as it is there.
  # NAVD_RT_DRIVERS=0 leaves the driver threads at SCHED_OTHER: they then find
  # a whole response per wake-up instead of waking for each partial write.
  local rt=()
  if [ -n "${NAVD_RT_PRIORITY:-}" ]; then
    rt=(-e "/^\[threads\]/,/^\[/ s/^mlockall = .*/mlockall = true/"
      -e "/^\[threads.filter\]/,/^\[/ s/^priority = .*/priority = $NAVD_RT_PRIORITY/")
    local t
    if [ "${NAVD_RT_DRIVERS:-1}" != 0 ]; then
      for t in imu gps mag; do
        rt+=(-e "/^\[threads.$t\]/,/^\[/ s/^priority = .*/priority = $((NAVD_RT_PRIORITY + 1))/")
      done
    fi
  fi
  sed -e 's/^host = .*/host = "127.0.0.1"/' \
    -e "/^\[imu.device\]/,/^\[/ s/^port = .*/port = $imu_port/" \
    -e "/^\[imu.device\]/,/^\[/ s/^poll_rate_hz = .*/poll_rate_hz = ${NAVD_CARD_POLL_HZ:-203.0}/" \
    -e "/^\[gps.device\]/,/^\[/ s|^path = .*|path = \"$live/gps\"|" \
    -e "/^\[mag.device\]/,/^\[/ s|^path = .*|path = \"$live/mag\"|" \
    -e '/^\[imu.device.data_ready\]/,/^\[/ s/^enabled = .*/enabled = false/' \
    -e '/^\[gps.device.pps\]/,/^\[/ s/^enabled = .*/enabled = false/' \
    -e "/^\[output.udp.nav\]/,/^\[/ s/^destinations = .*/destinations = [\"127.0.0.1:$port\"]/" \
    -e "/^\[output.udp.status\]/,/^\[/ s/^destinations = .*/destinations = [\"127.0.0.1:$port\"]/" \
    -e "/^\[output.udp.nmea\]/,/^\[/ s/^destinations = .*/destinations = [\"127.0.0.1:$((port + 1))\"]/" \
    "${rt[@]}" "$out/navd.toml" >"$out/navd_live.toml"
  env -u NOTIFY_SOCKET "$@" build/daemon/navd --config "$out/navd_live.toml" 2>"$live/navd.log" &
  local started=$!
  pids+=("$started")
  navd_pid=$started
  # Behind a prefix that forks (/usr/bin/time), navd is its child; env and
  # the like exec it in place.
  local exe child
  exe=$(readlink -f build/daemon/navd)
  for ((i = 0; i < 50; i++)); do
    [ "$(readlink "/proc/$started/exe" 2>/dev/null)" = "$exe" ] && break
    child=$(ps -o pid= --ppid "$started" | tr -d ' ')
    [ -n "$child" ] && { navd_pid=$child; break; }
    sleep 0.1
  done
  local mon_args=(--listen "127.0.0.1:$port" --csv "$live/nav.csv" --clock-offset "$offset")
  [ -t 1 ] || mon_args+=(--lines --interval 10)
  $navtool mon "${mon_args[@]}" &
  local mon_pid=$!
  pids+=("$mon_pid")
  if ! wait_exit "$replay_pid" $((live_s + 30)); then
    echo "navtool replay did not stop: $live/replay.txt" >&2
    return 1
  fi
  wait "$replay_pid" || { echo "navtool replay failed: $live/replay.err" >&2; return 1; }
  sleep 0.5  # navd's last solutions and status
  navd_live_before_stop
  kill -TERM "$navd_pid"
  wait_exit "$started" 5 || { echo "navd did not stop on SIGTERM: $live/navd.log" >&2; return 1; }
  wait "$started" || { echo "navd failed: $live/navd.log" >&2; return 1; }
  kill -TERM "$mon_pid"
  wait_exit "$mon_pid" 5 || { echo "navtool mon did not stop" >&2; return 1; }
  wait "$mon_pid" || { echo "navtool mon saw no datagram" >&2; return 1; }
}

# A hook for the caller, run just before navd's SIGTERM (navd_pid is set).
navd_live_before_stop() { :; }

# wait_exit PID SECONDS: waits for PID to end, at most SECONDS; 1 if it did not.
wait_exit() {
  local i
  for ((i = 0; i < $2 * 10; i++)); do
    kill -0 "$1" 2>/dev/null || return 0
    sleep 0.1
  done
  return 1
}

navd_live_cleanup() {
  local p
  for p in "${pids[@]}"; do
    kill -0 "$p" 2>/dev/null || continue
    kill -TERM "$p" 2>/dev/null || true
    wait_exit "$p" 3 || kill -KILL "$p" 2>/dev/null || true
  done
}
