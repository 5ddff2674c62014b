"""Soft real-time scheduling of a node's threads (Linux SCHED_FIFO), as ros2_control's controller_manager asks
for its control loop: tried at start-up, and where the machine does not allow it, said once and carried on.

A frame pipeline (camera -> pose -> odom) loses its latency to whatever else the machine runs: with the whole
camera-in-the-loop stack on 2 cores at load 4-5, pose_tracker's capture -> odom p99 was 80-263 ms at normal
priority and 37-38 ms with its and the camera's processes under SCHED_FIFO (bench/pose_tracking.py,
docs/pose_tracking.md). Every thread of the process is moved, not only the frame thread: a real-time thread
waiting for the GIL held by a normal one would wait for everything that preempts that one (priority
inversion), and threads made afterwards (HTTP handlers, readers) inherit the policy of the thread making them.
"""
import os

PRIORITY_RANGE = (0, 98)  # 99 is the kernel's own (watchdogs, migration); 0: leave the scheduling alone
PERMISSION_HINT = ('allow it with an rtprio limit (limits.conf: "@realtime - rtprio 98", then log in again; or '
                   'ulimit -r) or CAP_SYS_NICE')


def apply_to_process(priority: int):
    """Every thread of this process under SCHED_FIFO at priority (1-98); 0 leaves the scheduling as it is.

    Returns (applied, text): text says what was done, or why it was not, for the node's log. Never raises."""
    if priority <= 0:
        return False, 'normal scheduling (realtime_priority 0)'
    if not hasattr(os, 'sched_setscheduler'):
        return False, f'realtime_priority {priority} not applied: this system has no SCHED_FIFO'
    try:
        threads = sorted(int(task) for task in os.listdir('/proc/self/task'))
    except OSError:
        threads = [0]  # no /proc: the calling thread only
    moved = 0
    for thread in threads:
        try:
            os.sched_setscheduler(thread, os.SCHED_FIFO, os.sched_param(priority))
            moved += 1
        except ProcessLookupError:
            continue  # the thread ended meanwhile
        except OSError as error:
            if moved:  # never half real-time: the threads moved so far go back to normal
                for done in threads:
                    try:
                        os.sched_setscheduler(done, os.SCHED_OTHER, os.sched_param(0))
                    except OSError:
                        pass
            return False, (f'realtime_priority {priority} not applied ({error.strerror}): normal scheduling; '
                           + PERMISSION_HINT)
    return True, f'SCHED_FIFO priority {priority} on all {moved} threads'


def apply_and_log(logger, priority: int) -> str:
    """apply_to_process, told on a node's logger when asked for (info when done, a warning when refused);
    returns the text, for the node's diagnostics."""
    applied, text = apply_to_process(priority)
    if priority > 0:
        (logger.info if applied else logger.warning)(text)
    return text
