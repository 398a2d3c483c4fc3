# Every tagged thing of the simulated world (simulator only). frame_id: map; stamp: the
# simulated time the positions hold for (people walk).
Header header
GroundTruthObject[] objects
