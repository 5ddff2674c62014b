"""footpad_robot.realtime_priority: every thread of the process real-time, or none of them, and why not.

Each case runs in a child process of its own: the test process itself stays at normal priority."""
import json
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ElementTree

from conftest import REPO
from footpad_robot.realtime_priority import PRIORITY_RANGE

CHILD = textwrap.dedent('''
    import json, os, resource, sys, threading
    from footpad_robot.realtime_priority import apply_to_process
    priority, refuse = int(sys.argv[1]), sys.argv[2] == 'refuse'
    if refuse:  # as an ordinary user without an rtprio limit
        resource.setrlimit(resource.RLIMIT_RTPRIO, (0, 0))
        if os.geteuid() == 0:
            os.setgid(65534); os.setuid(65534)
    stop = threading.Event()
    workers = [threading.Thread(target=stop.wait) for _ in range(3)]
    for worker in workers:
        worker.start()
    applied, text = apply_to_process(priority)
    late = threading.Thread(target=lambda: policies.append(os.sched_getscheduler(0)))
    policies = []
    late.start(); late.join()
    threads = {int(t): os.sched_getscheduler(int(t)) for t in os.listdir('/proc/self/task')}
    stop.set()
    print(json.dumps({'applied': applied, 'text': text, 'policies': sorted(set(threads.values())),
                      'threads': len(threads), 'late': policies[0], 'fifo': os.SCHED_FIFO, 'other': os.SCHED_OTHER}))
''')


def run_child(priority, refuse=False):
    result = subprocess.run([sys.executable, '-c', CHILD, str(priority), 'refuse' if refuse else 'allow'],
                            capture_output=True, text=True, timeout=30)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_zero_leaves_the_scheduling_alone():
    result = run_child(0)
    assert not result['applied'] and result['text'] == 'normal scheduling (realtime_priority 0)'
    assert result['policies'] == [result['other']]


def test_all_threads_or_the_reason_why_not():
    result = run_child(10)
    if result['applied']:  # a machine that allows it (root, CAP_SYS_NICE or an rtprio limit >= 10)
        assert result['text'] == f"SCHED_FIFO priority 10 on all {result['threads']} threads"  # main + 3 workers
        assert result['policies'] == [result['fifo']] and result['late'] == result['fifo']
    else:
        assert 'not permitted' in result['text'] and result['policies'] == [result['other']]


def test_refused_it_says_why_and_how_to_allow_it_and_nothing_is_half_real_time():
    result = run_child(PRIORITY_RANGE[1], refuse=True)
    assert not result['applied']
    assert result['text'].startswith(f'realtime_priority {PRIORITY_RANGE[1]} not applied (Operation not permitted)')
    assert 'rtprio' in result['text']
    assert result['policies'] == [result['other']] and result['late'] == result['other']


def test_the_real_time_dds_profile_is_the_localhost_one_without_shared_memory():
    def canonical(name, drop_shared_memory):
        root = ElementTree.parse(REPO / 'config' / 'dds' / name).getroot()
        for parent in list(root.iter()):
            for child in list(parent):
                ids = [e.text for e in child.iter() if e.tag.endswith('transport_id')]
                is_shm = child.tag.endswith('transport_descriptor') and ids == ['shared_memory']
                if drop_shared_memory and (is_shm or (child.tag.endswith('transport_id') and child.text == 'shared_memory')):
                    parent.remove(child)
        for element in root.iter():
            element.attrib.pop('profile_name', None)
            element.text, element.tail = (element.text or '').strip(), ''
        return ElementTree.tostring(root)

    assert b'shared_memory' not in canonical('fastdds_localhost_realtime.xml', False)
    assert canonical('fastdds_localhost_realtime.xml', False) == canonical('fastdds_localhost.xml', True)
