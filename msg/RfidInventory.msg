# One complete inventory cycle of the RFID reader. A known tag that is not listed in
# readings for an antenna of `antennas` was NOT seen by that antenna in this cycle: that
# is information too (a miss).

# stamp: end of the cycle; frame_id: the reader's frame (e.g. base_link).
Header header
# The antennas interrogated in this cycle (0-based indices).
uint8[] antennas
# Duration of the cycle [s].
float32 cycle_duration_s
# Every tag seen, once per antenna that saw it.
RfidReading[] readings
