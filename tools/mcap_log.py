"""A small MCAP reader for the tools (plot-run, fit-compensation): teleopd's recordings
(log.mcap, --record) read as the CSV log's rows. Written from the MCAP specification (mcap.dev,
version 0): records are an opcode byte, a u64 little-endian length and the body; chunks hold
records, compressed with zstd (Debian's python3-zstandard) or stored. It streams the file from
the start, one record at a time (memory stays flat), so a recording cut short (SIGKILL, a full
disk) reads up to its last whole chunk.

The rows come from the /teleop/telemetry channel (std_msgs/msg/Float64MultiArray, one message
a tick, every CSV column in order); the column names are the metadata record
"teleop.telemetry", key "columns"."""
import struct
import sys

MAGIC = b"\x89MCAP0\r\n"
OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK, OP_METADATA = 0x03, 0x04, 0x05, 0x06, 0x0C
TELEMETRY_TOPIC = "/teleop/telemetry"
TELEMETRY_METADATA = "teleop.telemetry"


class McapError(Exception):
    pass


def measured_columns(header):
    """The columns of a log's measured displacement (x, y, z in base_link): what the simulated
    linear encoder reads (plunger_true_*, as the daemon scores it), or, in a log older than that
    column, the tool's true position (tool_true_*). Shared by plot-run and fit-compensation."""
    prefix = "plunger_true_" if "plunger_true_x" in header else "tool_true_"
    return [prefix + c for c in "xyz"]


def is_mcap(path):
    with open(path, "rb") as f:
        return f.read(8) == MAGIC


def _string(body, at):
    (n,) = struct.unpack_from("<I", body, at)
    return bytes(body[at + 4:at + 4 + n]).decode(), at + 4 + n


def _map(body, at):
    (n,) = struct.unpack_from("<I", body, at)
    end, at, out = at + 4 + n, at + 4, {}
    while at < end:
        key, at = _string(body, at)
        value, at = _string(body, at)
        out[key] = value
    return out, end


def _records(data, at=0):
    """(opcode, body) of each whole record in data from at; stops at a cut-off one."""
    while at + 9 <= len(data):
        op, n = struct.unpack_from("<BQ", data, at)
        if at + 9 + n > len(data):
            return  # the record being written when the file was cut
        yield op, memoryview(data)[at + 9:at + 9 + n]
        at += 9 + n


def _chunk_records(body):
    at = 8 + 8 + 8 + 4  # start and end time, uncompressed size, CRC
    compression, at = _string(body, at)
    (n,) = struct.unpack_from("<Q", body, at)
    payload = bytes(body[at + 8:at + 8 + n])
    if compression == "zstd":
        try:
            import zstandard
        except ImportError:
            raise McapError("reading a zstd MCAP needs Debian's python3-zstandard")
        (size,) = struct.unpack_from("<Q", body, 16)
        payload = zstandard.ZstdDecompressor().decompress(payload, max_output_size=size)
    elif compression:
        raise McapError(f"chunk compression {compression!r} is not supported")
    return _records(payload)


def _file_records(f):
    """(opcode, body) of each whole top-level record, read one at a time (memory stays flat)."""
    while True:
        head = f.read(9)
        if len(head) < 9:
            return
        op, n = struct.unpack("<BQ", head)
        body = f.read(n)
        if len(body) < n:
            return  # the record being written when the file was cut
        yield op, memoryview(body)


def messages(path):
    """(topic, log_time_ns, data, metadata) for every message of every whole chunk, in file
    order; metadata maps each metadata record's name to its key/value map seen so far."""
    channels, metadata = {}, {}

    def visit(records):
        for op, body in records:
            if op == OP_CHANNEL:
                (cid,) = struct.unpack_from("<H", body, 0)
                topic, _ = _string(body, 4)
                channels[cid] = topic
            elif op == OP_METADATA:
                name, at = _string(body, 0)
                metadata[name], _ = _map(body, at)
            elif op == OP_MESSAGE:
                cid, _seq, log_time = struct.unpack_from("<HIQ", body, 0)
                yield channels.get(cid), log_time, body[22:], metadata
            elif op == OP_CHUNK:
                yield from visit(_chunk_records(body))

    with open(path, "rb") as f:
        if f.read(8) != MAGIC:
            raise McapError(f"{path}: not an MCAP file (no magic)")
        yield from visit(_file_records(f))


def float64_array(cdr):
    """std_msgs/msg/Float64MultiArray's data from its CDR message (CDR_LE)."""
    if bytes(cdr[:2]) != b"\x00\x01":
        raise McapError("not a little-endian CDR message")
    body, at = cdr[4:], 0
    (dims,) = struct.unpack_from("<I", body, at)
    at += 4
    for _ in range(dims):  # label, size, stride
        (n,) = struct.unpack_from("<I", body, at)
        at = (at + 4 + n + 3) // 4 * 4 + 8
    at += 4  # data_offset
    (count,) = struct.unpack_from("<I", body, at)
    at = (at + 4 + 7) // 8 * 8
    return struct.unpack_from(f"<{count}d", body, at)


def header_and_rows(path):
    """The CSV log's header (a list of names) and its rows (lists of text, as csv.reader gives)."""
    rows = ((m, d) for topic, _t, d, m in messages(path) if topic == TELEMETRY_TOPIC)
    first = next(rows, None)
    if first is None:
        raise McapError(f"{path}: no {TELEMETRY_TOPIC} message in a whole chunk")
    meta, data = first
    columns = meta.get(TELEMETRY_METADATA, {}).get("columns")
    if not columns:
        raise McapError(f"{path}: no '{TELEMETRY_METADATA}' metadata naming the columns")
    header = columns.split(",")

    def text_rows():
        yield [_text(v) for v in float64_array(data)]
        for _m, d in rows:
            yield [_text(v) for v in float64_array(d)]

    return header, text_rows()


def _text(v):
    if v != v:
        return "nan"
    return repr(int(v)) if v.is_integer() and abs(v) < 2**53 else repr(v)


if __name__ == "__main__":  # mcap_log.py FILE.mcap: the messages per topic
    counts = {}
    for topic, _t, _d, _m in messages(sys.argv[1]):
        counts[topic] = counts.get(topic, 0) + 1
    for topic, n in sorted(counts.items()):
        print(f"{n:9d} {topic}")
