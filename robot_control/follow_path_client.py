"""The client side of path_follower's `follow_path` action (msg_defs/action/FollowPath), for nodes that poll.

follow_path and gas_survey drive their own state machines from timers, so the client never blocks: send()
returns a SentPath at once, and the action's answers (accepted or not, each feedback, the result) land in it
as the node's executor delivers them. cancel() asks the follower to stop the robot.
"""
from dataclasses import dataclass
from typing import Optional

from action_msgs.msg import GoalStatus
from rclpy.action import ActionClient

from msg_defs.action import FollowPath

ACTION_NAME = 'follow_path'
STATUS_NAMES = {GoalStatus.STATUS_SUCCEEDED: 'succeeded', GoalStatus.STATUS_ABORTED: 'aborted',
                GoalStatus.STATUS_CANCELED: 'canceled'}


@dataclass
class SentPath:
    """One goal as the client knows it."""
    accepted: Optional[bool] = None           # None until the follower answers
    feedback: Optional[FollowPath.Feedback] = None  # the latest
    feedback_count: int = 0
    status: int = GoalStatus.STATUS_UNKNOWN   # the final status, once there is a result
    result: Optional[FollowPath.Result] = None
    handle: object = None                     # rclpy's ClientGoalHandle, once accepted

    @property
    def done(self) -> bool:
        """The goal is over: refused, or ended with a result."""
        return self.accepted is False or self.result is not None

    @property
    def completed(self) -> bool:
        return self.result is not None and self.result.completed

    @property
    def status_name(self) -> str:
        if self.accepted is False:
            return 'rejected'
        return STATUS_NAMES.get(self.status, 'active' if self.accepted else 'sent')


class FollowPathClient:
    def __init__(self, node, action_name: str = ACTION_NAME):
        self._client = ActionClient(node, FollowPath, action_name)

    def server_ready(self) -> bool:
        return self._client.server_is_ready()

    def send(self, path) -> SentPath:
        """Send a nav_msgs/Path as a goal; a goal already running on the follower is replaced by it."""
        sent = SentPath()

        def on_feedback(message):
            sent.feedback, sent.feedback_count = message.feedback, sent.feedback_count + 1

        def on_result(future):
            response = future.result()
            sent.status, sent.result = response.status, response.result

        def on_response(future):
            sent.handle = future.result()
            sent.accepted = bool(sent.handle.accepted)
            if sent.accepted:
                sent.handle.get_result_async().add_done_callback(on_result)

        self._client.send_goal_async(FollowPath.Goal(path=path), feedback_callback=on_feedback) \
            .add_done_callback(on_response)
        return sent

    @staticmethod
    def cancel(sent: SentPath):
        """Ask the follower to cancel sent (it stops the robot); returns the request's future, or None."""
        if sent is not None and sent.handle is not None and not sent.done:
            return sent.handle.cancel_goal_async()
        return None
