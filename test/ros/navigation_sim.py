#!/usr/bin/python3
"""Checker of test/ros/navigation_sim.test: drives the simulated robot with the go_to_node
action and checks what a user sees: refusals with reasons, feedback through the route's nodes,
arrival by the ground truth, and that cancel stops the robot."""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry, Path
from rfid_stereo_nav.msg import GoToNodeAction, GoToNodeGoal

# maps/corridor.topo.yaml
NODE_B = (4.0, 0.0)


class NavigationSim(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('navigation_sim_checker')
        cls.truth = None
        cls.route = None
        cls.fixes = []
        cls.estimate = None
        cls.localizer_status = 'no diagnostics from the landmark localizer'
        rospy.Subscriber('/diagnostics', DiagnosticArray, cls.on_diagnostics)
        rospy.Subscriber('/ground_truth/odom', Odometry, cls.on_truth)
        rospy.Subscriber('/localization/landmark_pose', PoseWithCovarianceStamped, cls.fixes.append)
        rospy.Subscriber('/localization/pose', PoseWithCovarianceStamped, cls.on_estimate)
        rospy.Subscriber('/navigation/route', Path, cls.on_route)
        cls.client = actionlib.SimpleActionClient('/go_to_node', GoToNodeAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), 'no go_to_node server'
        # As a user would: once the robot is on the map (the navigator refuses goals without
        # a pose, rightly).
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while cls.estimate is None and rospy.Time.now() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        assert cls.estimate is not None, 'no localization/pose after 60 s'
        rospy.sleep(1.0)

    @classmethod
    def on_truth(cls, msg):
        cls.truth = msg

    @classmethod
    def on_estimate(cls, msg):
        cls.estimate = msg

    @classmethod
    def on_diagnostics(cls, msg):
        # Kept to say why, should the localizer give no fix.
        for status in msg.status:
            if 'landmark localization' in status.name:
                cls.localizer_status = '%s: %s' % (status.message, ', '.join(
                    '%s %s' % (kv.key, kv.value) for kv in status.values))

    @classmethod
    def on_route(cls, msg):
        cls.route = msg

    def run_goal(self, node_id, timeout_s, feedback=None):
        self.client.send_goal(GoToNodeGoal(node_id=node_id),
                              feedback_cb=feedback.append if feedback is not None else None)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout_s)),
                        'no result for %s after %.0f s' % (node_id, timeout_s))
        return self.client.get_state(), self.client.get_result()

    def test_1_unknown_node_is_refused_with_the_reason(self):
        state, result = self.run_goal('Z', 20.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertFalse(result.success)
        self.assertIn("'Z' is not in the map", result.message)

    def test_2_reaches_b_through_the_nodes(self):
        feedback = []
        state, result = self.run_goal('B', 90.0, feedback)
        self.assertEqual(state, GoalStatus.SUCCEEDED, result.message)
        self.assertTrue(result.success)
        self.assertEqual(result.final_node, 'B')
        self.assertTrue(feedback, 'no feedback')
        self.assertEqual(feedback[0].current_node, 'A')
        self.assertEqual(list(feedback[0].remaining_route), ['B'])
        self.assertGreater(feedback[0].distance_remaining_m, 3.0)
        self.assertLess(feedback[-1].distance_remaining_m, 0.5)
        self.assertIsNotNone(self.route)
        self.assertEqual(self.route.header.frame_id, 'map')
        last = self.route.poses[-1].pose.position
        self.assertAlmostEqual(last.x, NODE_B[0], places=6)
        p = self.truth.pose.pose.position
        # The odometry the robot drives on drifts from the truth: 0.3 m, as the evaluator allows.
        self.assertLess(math.hypot(p.x - NODE_B[0], p.y - NODE_B[1]), 0.3,
                        'truth at (%.2f, %.2f)' % (p.x, p.y))
        # The localizer agrees with the truth (its fixes are checked on the way on to F).
        self.assertIsNotNone(self.estimate)
        self.assertEqual(self.estimate.header.frame_id, 'map')
        e = self.estimate.pose.pose.position
        self.assertLess(math.hypot(e.x - p.x, e.y - p.y), 0.15,
                        'estimate (%.2f, %.2f), truth (%.2f, %.2f)' % (e.x, e.y, p.x, p.y))

    def test_3_cancel_stops_the_robot(self):
        start_x = self.truth.pose.pose.position.x
        self.client.send_goal(GoToNodeGoal(node_id='F'))
        # Progress, not a speed sampled at one instant: the robot may be turning on the spot or
        # making way at that instant, and a loaded machine slows the first plan.
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while self.truth.pose.pose.position.x < start_x + 0.3 and \
                rospy.Time.now() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        self.assertGreater(self.truth.pose.pose.position.x, start_x + 0.3,
                           'not moving towards F')
        # On past B, the markers of C and D come into view once the reader has read their tags
        # (from about 2.5 m: by then the nearer pair of each node is already out of the camera's
        # 43 deg view, so a fix may wait for D's): the localizer has fixed the pose by x 13.
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while not self.fixes and self.truth.pose.pose.position.x < 13.0 and \
                rospy.Time.now() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        self.assertGreater(len(self.fixes), 0, 'no landmark fix from A to x %.1f (%s)'
                           % (self.truth.pose.pose.position.x, self.localizer_status))
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        rospy.sleep(2.0)
        speed = math.hypot(self.truth.twist.twist.linear.x, self.truth.twist.twist.linear.y)
        self.assertLess(speed, 0.02, 'still moving after cancel')


if __name__ == '__main__':
    rostest.rosrun('rfid_stereo_nav', 'navigation_sim', NavigationSim)
