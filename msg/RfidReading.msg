# One tag seen by one antenna in one inventory cycle of the RFID reader.

# The reader's identifier of the tag (hex digits for the Kenwood S1500).
string tag_id
# Index (0-based) of the antenna that saw the tag; its TF frame is configured in
# tag_localizer (antenna_frames).
uint8 antenna
# False when the reader reports no signal strength (then rssi_dbm is meaningless).
bool rssi_valid
# Received signal strength [dBm].
float32 rssi_dbm
# The tag's 72 bytes of user memory when they were read in this cycle, else empty
# (layout: docs/tag_memory.md).
uint8[] memory
