# Every object the perception nodelet found in one stereo frame. frame_id: the map frame;
# stamp: the stamp of the left image the objects were measured in. Empty when nothing was
# found (also published then, so a listener sees that the frame was processed).
Header header
DetectedObject[] objects
