#!/usr/bin/python3
"""grab_frames: a ROS node that saves left-camera frames of a simulated run at given simulated
times, with what the stack knows drawn on them: every RFID tag estimate (red: its position
projected from the robot's own belief of its pose, map -> stereo_left_optical in TF, as a
vertical bar from the floor to 1 m) and, for comparison, where the tags really are (green).

The antennas look 45 deg to the sides and the camera ahead, so a tag is mostly estimated
once it is beside the robot, out of view: pick times when the robot approaches an object.

Parameters: ~out_dir (required), ~times_s (simulated seconds, list; default [10, 20, 30, 40]).
Writes OUT_DIR/frame_TTs.png for each time.
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rospy  # noqa: E402
import tf2_ros  # noqa: E402
from rfid_stereo_nav.msg import GroundTruthObjectArray, TagEstimateArray  # noqa: E402
from sensor_msgs.msg import CameraInfo, Image  # noqa: E402

# ROS time of simulated time 0 (src/nodelets/simulator_nodelet.cpp: kEpochS).
EPOCH_S = 1.0


def quaternion_matrix(q):
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


class Grabber:
    def __init__(self):
        self.out_dir = rospy.get_param("~out_dir")
        self.times = sorted(float(t) for t in rospy.get_param("~times_s", [10, 20, 30, 40]))
        os.makedirs(self.out_dir, exist_ok=True)
        self.buffer = tf2_ros.Buffer(rospy.Duration(30))
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.info = None
        self.estimates = []
        self.truth = []
        rospy.Subscriber("stereo/left/camera_info", CameraInfo, self.on_info, queue_size=1)
        rospy.Subscriber("rfid/tag_estimates", TagEstimateArray, self.on_estimates, queue_size=1)
        rospy.Subscriber("ground_truth/objects", GroundTruthObjectArray, self.on_truth,
                         queue_size=1)
        rospy.Subscriber("stereo/left/image_raw", Image, self.on_image, queue_size=1,
                         buff_size=2 ** 24)

    def on_info(self, m):
        self.info = m

    def on_estimates(self, m):
        self.estimates = m.estimates

    def on_truth(self, m):
        self.truth = m.objects

    def on_image(self, m):
        if not self.times or self.info is None:
            return
        t = m.header.stamp.to_sec() - EPOCH_S
        if t < self.times[0]:
            return
        self.times.pop(0)
        try:
            tf = self.buffer.lookup_transform(m.header.frame_id, "map", m.header.stamp,
                                              rospy.Duration(1.0))
        except tf2_ros.TransformException as e:
            rospy.logwarn("grab_frames: no map -> %s at %.2f s: %s", m.header.frame_id, t, e)
            return
        rot = quaternion_matrix(tf.transform.rotation)
        tr = tf.transform.translation
        shift = np.array([tr.x, tr.y, tr.z])
        k = self.info.K

        def project(x, y, z):
            p = rot @ np.array([x, y, z]) + shift
            if p[2] < 0.3:
                return None
            return k[0] * p[0] / p[2] + k[2], k[4] * p[1] / p[2] + k[5]

        img = np.frombuffer(m.data, dtype=np.uint8).reshape(m.height, m.width, 3)[:, :, ::-1]
        fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=100)
        ax.imshow(img)
        ax.set_xlim(0, m.width)
        ax.set_ylim(m.height, 0)
        ax.axis("off")
        for objs, colour, tag_of, xy in (
                (self.truth, "#40ff60", lambda o: o.tag_id, lambda o: (o.pose.position.x, o.pose.position.y)),
                (self.estimates, "#ff4040", lambda e: e.tag_id,
                 lambda e: (e.pose.pose.position.x, e.pose.pose.position.y))):
            for o in objs:
                x, y = xy(o)
                a, b = project(x, y, 0.0), project(x, y, 1.0)
                if a is None or b is None or not (0 <= a[0] < m.width):
                    continue
                ax.plot([a[0], b[0]], [a[1], b[1]], "-", color=colour, lw=2)
                if colour == "#ff4040" or not tag_of(o).startswith("1"):
                    ax.text(b[0], b[1] - 4, tag_of(o), color=colour, fontsize=7, ha="center")
        ax.set_title("t = %.0f s: RFID estimates (red) and truth (green)" % t, fontsize=9)
        path = os.path.join(self.out_dir, "frame_%03ds.png" % int(round(t)))
        fig.savefig(path, bbox_inches="tight")
        plt.close(fig)
        rospy.loginfo("grab_frames: wrote %s", path)


if __name__ == "__main__":
    rospy.init_node("grab_frames")
    Grabber()
    rospy.spin()
