#!/usr/bin/python3
# Writes wide_header.csv: a header of 200000 distinct column names (1.9 MB) and one row. DelimitedLogReader checks
# the names for duplicates pair by pair (io/delimited_log_reader.cpp:95, O(columns^2)): 60000 columns take 2.7 s,
# this file more than 30 s (libFuzzer times out at 10 s). The file is generated, not committed, to keep the tree small.
n = 200000
with open("wide_header.csv", "w") as f:
    f.write(",".join("c%d" % i for i in range(n)) + "\n" + ",".join("1" for _ in range(n)) + "\n")
