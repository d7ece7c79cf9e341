#!/bin/sh
# can-utils in the vcan VM: a frame sent with cansend is printed by candump. A sanity check of the image (the
# tools and their libraries are there, vcan0 carries frames) for those who debug with these tools in the guest.
set -u
expected='vcan0  123   [4]  DE AD BE EF'

# candump exits after one frame matching id 0x123, or after 10 s without any frame.
candump -n 1 -T 10000 vcan0,123:7FF > /tmp/candump.txt &
candump_pid=$!
# candump may not have bound its socket yet: send until it has seen a frame, 5 s at most.
attempt=0
while kill -0 "$candump_pid" 2>/dev/null && [ "$attempt" -lt 50 ]; do
  cansend vcan0 123#DEADBEEF || exit 1
  attempt=$((attempt + 1))
  sleep 0.1
done
wait "$candump_pid"
candump_rc=$?

printed=$(sed 's/^ *//' /tmp/candump.txt)
echo "candump (exit $candump_rc, after $attempt cansend): $printed"
if [ "$candump_rc" -ne 0 ] || [ "$printed" != "$expected" ]; then
  echo "FAILED: expected candump to print '$expected'"
  exit 1
fi
echo "can-utils: cansend -> candump ok"
