#!/usr/bin/python3
"""Reference values for tests/core/rng_test.cpp, from the published algorithms and not from foglab's code.

splitmix64 and xoshiro256++ are transcribed from the reference C sources of Blackman and Vigna
(https://prng.di.unimi.it/splitmix64.c, https://prng.di.unimi.it/xoshiro256plusplus.c). The transcription is
checked first against the values every port checks against (splitmix64 from state 0; xoshiro256++ from the state
{1, 2, 3, 4}, as in rand_xoshiro's tests). The seeded streams then follow core/rng.hpp's documented seeding: the
splitmix64 state seed ^ (0xD1B54A32D192ED03 * (stream_id + 1)), four outputs of it as the xoshiro state.
Run: /usr/bin/python3 tests/core/rng_reference.py
"""
M = (1 << 64) - 1


def splitmix64(state):
    state = (state + 0x9E3779B97F4A7C15) & M
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
    return state, z ^ (z >> 31)


def rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & M


def xoshiro_next(s):
    result = (rotl((s[0] + s[3]) & M, 23) + s[0]) & M
    t = (s[1] << 17) & M
    s[2] ^= s[0]
    s[3] ^= s[1]
    s[1] ^= s[2]
    s[0] ^= s[3]
    s[2] ^= t
    s[3] = rotl(s[3], 45)
    return result


def seeded(seed, stream_id):
    st = seed ^ ((0xD1B54A32D192ED03 * (stream_id + 1)) & M)
    s = []
    for _ in range(4):
        st, z = splitmix64(st)
        s.append(z)
    return s


st = 0
sm = []
for _ in range(3):
    st, z = splitmix64(st)
    sm.append(z)
assert sm == [0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F]
s = [1, 2, 3, 4]
assert [xoshiro_next(s) for _ in range(4)] == [41943041, 58720359, 3588806011781223, 3591011842654386]

for seed, stream in [(1, 0), (42, 1), (0, 3)]:
    s = seeded(seed, stream)
    print(f"seed {seed} stream {stream}: " + ", ".join(f"0x{xoshiro_next(s):016X}ULL" for _ in range(5)))
