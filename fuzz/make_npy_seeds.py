#!/usr/bin/python3
# Writes the .npy seeds of corpus/log_npy (NumPy format 1.0/2.0/3.0, written by hand so numpy is not needed):
# run from fuzz/ as /usr/bin/python3 make_npy_seeds.py.
import struct


def npy(path, header, payload, version=1):
    text = header
    prefix = 10 if version == 1 else 12
    pad = (-(prefix + len(text) + 1)) % 64
    text = (text + " " * pad + "\n").encode("latin1")
    magic = b"\x93NUMPY" + bytes([version, 0])
    size = struct.pack("<H", len(text)) if version == 1 else struct.pack("<I", len(text))
    with open(path, "wb") as f:
        f.write(magic + size + text + payload)


d = "corpus/log_npy/"
npy(d + "f8_1d.npy", "{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }",
    struct.pack("<4d", 0.1, -0.2, 0.3, 1e-9))
npy(d + "f4_2d.npy", "{'descr': '<f4', 'fortran_order': False, 'shape': (3, 2), }",
    struct.pack("<6f", 0.0, 1.0, 0.01, 1.5, 0.02, -2.0))
npy(d + "i4_1d.npy", "{'descr': '<i4', 'fortran_order': False, 'shape': (3,), }", struct.pack("<3i", 1, -2, 3))
npy(d + "u2_1d_v2.npy", "{'descr': '<u2', 'fortran_order': False, 'shape': (2,), }", struct.pack("<2H", 7, 65535),
    version=2)
npy(d + "structured.npy",
    "{'descr': [('time_s', '<f8'), ('rate_deg_per_h', '<f8'), ('resets', '<i8')], 'fortran_order': False, "
    "'shape': (2,), }",
    struct.pack("<ddqddq", 0.0, 0.5, 0, 0.01, 0.6, 1))
npy(d + "structured_v3.npy", "{'descr': [('t', '<f4'), ('w', '<i2')], 'fortran_order': False, 'shape': (2,), }",
    struct.pack("<fhfh", 0.0, 3, 0.5, -4), version=3)
