# rfid_reader: the Kenwood S1500 RFID reader on a serial line (docs/rfid_reader_protocol.md).
# Units are in the key names; ~port and ~baud can also be set as ROS params
# (launch/include/drivers.launch). Every key is optional; an unknown key is an error.

codec: rsn_v1                 # framing on the line (PROVISIONAL, see the protocol doc)
antennas: [0, 1]              # interrogated each cycle; frames in tag_localizer.yaml
cycle_rate_hz: 10.0           # inventory cycles per second [Hz]
cycle_timeout_s: 0.5          # longest wait for a cycle's end [s]
memory_timeout_s: 0.3         # longest wait for one memory read or write [s]
retries: 2                    # further attempts of a memory read or write
read_memory_on_first_sight: true  # read the 72 memory bytes of a tag the first time it is seen
frame_id: base_link           # frame_id of rfid/inventory
baud: 38400
reconnect_initial_s: 0.5      # wait after the line is lost, doubled per failed attempt [s]
reconnect_max_s: 8.0          # ... up to this [s]
max_consecutive_failures: 5   # failed cycles in a row before the line counts as lost
