#!/bin/bash
# usage: interrupt_after_start.sh DELAY COMMAND...: starts COMMAND, waits until the process
# catches SIGINT (its handler is installed: SigCgt in /proc/PID/status), waits DELAY seconds
# more, sends SIGINT and exits with COMMAND's status. A fixed delay from the start instead races
# with the program's loading on a busy machine: a signal before the handler kills it outright.
delay=$1
shift
"$@" >/dev/null &
pid=$!
for _ in $(seq 4000); do
  mask=$(awk '/^SigCgt/ {print $2}' "/proc/$pid/status" 2>/dev/null)
  [ -z "$mask" ] && break                # the process has ended
  (( 0x$mask & 2 )) && break            # SIGINT (2) is caught: bit 1
  sleep 0.005
done
sleep "$delay"
kill -INT "$pid" 2>/dev/null
wait "$pid"
