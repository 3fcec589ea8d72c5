#!/bin/sh
# interrupt_when.sh FILE COMMAND...: run COMMAND, send it SIGINT as soon as
# FILE exists, and exit with COMMAND's own exit code. Waiting for a file the
# run writes (its first checkpoint) makes the interrupt land mid-run on a
# machine of any speed, where a fixed delay raced the run's end.
file=$1
shift
"$@" &
pid=$!
tries=0
while [ ! -e "$file" ]; do
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "interrupt_when: the command ended before $file appeared" >&2
    wait "$pid"
    exit 99  # no code of the policy: the row fails
  fi
  tries=$((tries + 1))
  if [ "$tries" -gt 6000 ]; then  # 60 s
    echo "interrupt_when: $file did not appear within 60 s" >&2
    kill -KILL "$pid"
    exit 98
  fi
  sleep 0.01
done
kill -INT "$pid"
wait "$pid"
