#!/usr/bin/python3
"""Checker of test/ros/perception_bad_input.test: feeds the perception nodelet a tracked chair
and then one kind of bad stereo input after another; for each, the nodelet must log a warning
naming the problem on /rosout, publish no detection, and stay alive."""
import os
import subprocess
import tempfile
import unittest

import numpy as np
import rosnode
import rospy
import rostest
from rfid_stereo_nav.msg import (DetectedObjectArray, RfidInventory, RfidReading, TagEstimate,
                                 TagEstimateArray)
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import CameraInfo, Image

NODE = '/perception'
FX, CX, CY, BASELINE_M = 810.0, 319.5, 239.5, 0.12
CHAIR_ID = '20000001'
CHAIR_YAML = """kind: obstacle
object_class: chair
hue_min: 0
hue_max: 8
sat_min: 120
val_min: 60
footprint_length_m: 0.45
footprint_width_m: 0.45
radius_m: 0.32
height_m: 0.85
label: red chair
"""


def chair_memory():
    with tempfile.NamedTemporaryFile('w', suffix='.yaml', delete=False) as f:
        f.write(CHAIR_YAML)
    # Not rosrun: the package also has a folder named tag_memory (the fuzz corpus).
    tool = next(p + '/lib/rfid_stereo_nav/tag_memory'
                for p in os.environ['CMAKE_PREFIX_PATH'].split(':')
                if os.path.exists(p + '/lib/rfid_stereo_nav/tag_memory'))
    out = subprocess.run([tool, 'encode', '--yaml', f.name, '--hex'], check=True,
                         capture_output=True, text=True).stdout
    return list(bytes.fromhex(''.join(out.split())))


def info(width=640, height=480, fx=FX, right=False):
    m = CameraInfo()
    m.header.frame_id = 'stereo_right_optical' if right else 'stereo_left_optical'
    m.width, m.height = width, height
    m.distortion_model = 'plumb_bob'
    m.D = [0.0] * 5
    m.K = [fx, 0, CX, 0, fx, CY, 0, 0, 1]
    m.R = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    m.P = [fx, 0, CX, -fx * BASELINE_M if right else 0.0, 0, fx, CY, 0, 0, 0, 1, 0]
    return m


def image(width=640, height=480, encoding='bgr8', black=False, seed=0):
    m = Image()
    m.header.frame_id = 'stereo_left_optical'
    m.width, m.height, m.encoding = width, height, encoding
    channels, dtype = {'bgr8': (3, np.uint8), 'mono16': (1, np.uint16)}[encoding]
    shape = (height, width, channels)
    data = np.zeros(shape, dtype) if black else \
        np.random.default_rng(seed).integers(0, 255, shape).astype(dtype)
    m.step = width * channels * np.dtype(dtype).itemsize
    m.data = data.tobytes()
    return m


class PerceptionBadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.warnings = []
        cls.objects_seen = 0
        cls.arrays_seen = 0
        rospy.Subscriber('/rosout', Log, cls.on_log, queue_size=100)
        rospy.Subscriber('perception/obstacles', DetectedObjectArray, cls.on_obstacles)
        cls.estimates_pub = rospy.Publisher('rfid/tag_estimates', TagEstimateArray, queue_size=2)
        cls.inventory_pub = rospy.Publisher('rfid/inventory', RfidInventory, queue_size=2,
                                            latch=True)
        cls.pubs = {name: rospy.Publisher('stereo/%s' % name, kind, queue_size=2)
                    for name, kind in [('left/image_raw', Image), ('left/camera_info', CameraInfo),
                                       ('right/image_raw', Image), ('right/camera_info', CameraInfo)]}
        cls.chair_x = 2.0
        inventory = RfidInventory()
        inventory.header.stamp = rospy.Time.now()
        inventory.antennas = [0]
        inventory.readings = [RfidReading(tag_id=CHAIR_ID, antenna=0, memory=chair_memory())]
        cls.inventory_pub.publish(inventory)
        cls.timer = rospy.Timer(rospy.Duration(0.5), cls.publish_estimates)

    @classmethod
    def on_log(cls, m):
        if m.name == NODE and m.level >= Log.WARN:
            cls.warnings.append(m.msg)

    @classmethod
    def on_obstacles(cls, m):
        cls.arrays_seen += 1
        cls.objects_seen += len(m.objects)

    @classmethod
    def publish_estimates(cls, _event):
        e = TagEstimate(tag_id=CHAIR_ID, kind=TagEstimate.KIND_OBSTACLE,
                        object_class=TagEstimate.CLASS_CHAIR, label='red chair',
                        state=TagEstimate.STATE_TRACKING, area90_m2=0.3)
        e.pose.pose.position.x = cls.chair_x
        e.pose.pose.orientation.w = 1.0
        e.pose.covariance = [0.0] * 36
        e.pose.covariance[0] = e.pose.covariance[7] = 0.02
        msg = TagEstimateArray(estimates=[e])
        msg.header.frame_id = 'map'
        msg.header.stamp = rospy.Time.now()
        cls.estimates_pub.publish(msg)

    def feed_until_warned(self, expect, left_image, left_info, right_image, right_info,
                          timeout_s=30.0):
        """Publishes the pair at 10 Hz until a warning with every string of expect arrives."""
        start = len(self.warnings)
        deadline = rospy.get_time() + timeout_s
        while not rospy.is_shutdown() and rospy.get_time() < deadline:
            stamp = rospy.Time.now()
            for name, msg in [('left/image_raw', left_image), ('left/camera_info', left_info),
                              ('right/image_raw', right_image), ('right/camera_info', right_info)]:
                msg.header.stamp = stamp
                self.pubs[name].publish(msg)
            for w in self.warnings[start:]:
                if all(e in w for e in expect):
                    return w
            rospy.sleep(0.1)
        self.fail('no warning containing %s; got %s' % (expect, self.warnings[start:]))

    def assert_alive_and_silent(self):
        self.assertTrue(rosnode.rosnode_ping(NODE, max_count=1), NODE + ' died')
        self.assertEqual(self.objects_seen, 0, 'bad input gave a detection')

    def test_1_wrong_encoding(self):
        self.chair_x = 2.0
        self.feed_until_warned(["encoding 'mono16' is not supported"],
                               image(encoding='mono16'), info(), image(), info(right=True))
        self.assert_alive_and_silent()

    def test_2_wrong_size(self):
        self.feed_until_warned(['left image is 320x240', 'camera_info says 640x480'],
                               image(320, 240), info(), image(), info(right=True))
        self.assert_alive_and_silent()

    def test_3_zero_focal_length(self):
        self.feed_until_warned(['left camera_info K has fx 0'],
                               image(), info(fx=0.0), image(), info(right=True))
        self.assert_alive_and_silent()

    def test_4_left_right_sizes_differ(self):
        self.feed_until_warned(['left and right camera_info sizes differ'],
                               image(), info(), image(320, 240), info(320, 240, right=True))
        self.assert_alive_and_silent()

    def test_5_missing_baseline(self):
        right = info(right=True)
        right.P[3] = 0.0
        self.feed_until_warned(['right camera_info P[3] is 0: no baseline'],
                               image(), info(), image(), right)
        self.assert_alive_and_silent()

    def test_6_roi_off_the_image(self):
        type(self).chair_x = -2.0  # behind the camera
        self.feed_until_warned(['tag ' + CHAIR_ID, 'region of interest off the image'],
                               image(), info(), image(seed=1), info(right=True))
        self.assert_alive_and_silent()

    def test_7_no_depth(self):
        type(self).chair_x = 2.0
        arrays_before = self.arrays_seen
        self.feed_until_warned(['tag ' + CHAIR_ID, 'no depth in the region'],
                               image(black=True), info(), image(black=True), info(right=True))
        self.assert_alive_and_silent()
        # Frames it could read are processed and answered, empty.
        self.assertGreater(self.arrays_seen, arrays_before)


if __name__ == '__main__':
    rospy.init_node('perception_bad_input_checker')
    rostest.rosrun('rfid_stereo_nav', 'perception_bad_input', PerceptionBadInput)
