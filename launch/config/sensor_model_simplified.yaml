# The paper's simplified RFID sensor model (its Fig. 6): likelihood 0.9 inside the major
# detection area of about 4 m x 1.8 m in front of the antenna, 0.5 outside.
# Antenna frame: x along the boresight, y to the left [m].
type: simplified
description: "paper, Fig. 6"
near_m: 0.0      # near edge of the area along the boresight [m]
range_m: 4.0     # far edge of the area along the boresight [m]
width_m: 1.8     # full width across the boresight, centred [m]
p_inside: 0.9    # P(seen | tag inside the area)
p_outside: 0.5   # P(seen | tag outside the area)
