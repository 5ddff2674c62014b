"""The board protocol: every message survives the wire, and the decoder survives anything."""
import random
import struct
from dataclasses import fields

from hypothesis import given, settings
from hypothesis import strategies as st

from robot_driver.board import protocol as bp

FUZZ_INPUTS = 40_000  # random byte strings, truncations, bit flips and splices fed by the seeded loop below

SAMPLES = [
    bp.Hello(session=0xDEADBEEF), bp.SetDrive(480.0, 410.0, -60.0, 60.0, 0, 1, 7), bp.GetStatus(), bp.Heartbeat(7),
    bp.SetAdcStream(20, 7), bp.HelloReply(2, 'FP-0001', 1, 2, 3, 500.0, 100.0, 450.0, 125.0, 500, 12, 3.3, 2500.0, 1250.0),
    bp.Ack(bp.RESULT_OUT_OF_RANGE), bp.Status(3.71, 498.0, bp.FAULT_BATTERY_LOW, 123456, 500.0, 410.0, 1.0, -1.0, 1),
    bp.Output(bp.RESULT_OK, 412.5, 410.0, -25.0, 25.0, 0, 1), bp.AdcSample(0, 4095),
]


def float32(value):
    return struct.unpack('<f', struct.pack('<f', value))[0]


def test_every_message_type_round_trips():
    decoder = bp.FrameDecoder()
    wire = b''.join(bp.encode(message, seq) for seq, message in enumerate(SAMPLES, start=250))
    frames = decoder.feed(wire)
    assert [frame.seq for frame in frames] == [(250 + i) & 0xFF for i in range(len(SAMPLES))]
    for frame, message in zip(frames, SAMPLES):
        assert type(frame.message) is type(message)
        for field in fields(message):
            sent, got = getattr(message, field.name), getattr(frame.message, field.name)
            assert got == (float32(sent) if isinstance(sent, float) else sent), field.name
    assert decoder.bad_frames == 0 and set(bp.MESSAGE_TYPES) == {type(m).TYPE for m in SAMPLES}


def test_frames_split_anywhere_still_decode():
    wire = b''.join(bp.encode(message, 1) for message in SAMPLES)
    for cut in range(len(wire)):
        decoder = bp.FrameDecoder()
        assert len(decoder.feed(wire[:cut]) + decoder.feed(wire[cut:])) == len(SAMPLES)


def test_resynchronises_after_garbage_and_counts_it():
    decoder = bp.FrameDecoder()
    good = bp.encode(bp.SetDrive(100.0, 200.0, 0.0, 0.0, 0, 1), 9)
    frames = decoder.feed(b'\x13\x37junk' + good[:5] + b'\x00' + bytes(300) + b'\xff' * 200 + b'\x00' + good)
    assert [frame.seq for frame in frames] == [9]
    assert decoder.errors['too long'] == 1 and decoder.bad_frames >= 2


@settings(max_examples=1500, deadline=None)
@given(st.lists(st.binary(max_size=200), max_size=8))
def test_random_bytes_never_raise(chunks):
    decoder = bp.FrameDecoder()
    for chunk in chunks:
        for frame in decoder.feed(chunk):
            assert isinstance(frame.message, bp.Message)


@settings(max_examples=1500, deadline=None)
@given(st.sampled_from(SAMPLES), st.integers(0, 255), st.data())
def test_damaged_frames_are_counted_never_delivered_wrong(message, seq, data):
    frame = bytearray(bp.encode(message, seq))
    position = data.draw(st.integers(0, len(frame) - 2))
    frame[position] ^= data.draw(st.integers(1, 255))
    decoder = bp.FrameDecoder()
    decoded = decoder.feed(bytes(frame) + b'\x00')
    # One flipped byte: CRC-16 catches it, or the frame falls apart at an inserted delimiter.
    assert decoded == [] and decoder.bad_frames >= 1


def test_seeded_fuzz_loop():
    """Random, truncated, bit-flipped and spliced frames: no exception escapes, every bad frame is counted."""
    rng = random.Random(4)
    valid = [bp.encode(message, rng.randrange(256)) for message in SAMPLES]
    decoder = bp.FrameDecoder()
    delivered = expected_good = 0
    for i in range(FUZZ_INPUTS):
        kind = i % 4
        if kind == 0:
            data = rng.randbytes(rng.randrange(1, 160))
        elif kind == 1:
            frame = rng.choice(valid)
            data = frame[:rng.randrange(1, len(frame))]  # truncated: completed by the next input's delimiter
        elif kind == 2:
            frame = bytearray(rng.choice(valid))
            frame[rng.randrange(len(frame) - 1)] ^= 1 << rng.randrange(8)
            data = bytes(frame)
        else:
            data = b'\x00' + rng.choice(valid)  # a delimiter first ends whatever came before
            expected_good += 1
        delivered += len(decoder.feed(data))
    assert delivered >= expected_good  # every intact frame got through
    assert decoder.bad_frames > FUZZ_INPUTS // 4
    assert decoder.frames == delivered
