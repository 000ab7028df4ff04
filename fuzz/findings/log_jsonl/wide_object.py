#!/usr/bin/python3
# Writes wide_object.jsonl: one line, an object of 50000 numeric keys (0.5 MB). The reader parses each line into an
# nlohmann::ordered_json (io/json_lines_log_reader.cpp:67), whose ordered_map finds a key by linear search, so a line
# of n keys costs O(n^2): this line takes about 8 s of CPU in the Release build, longer under the sanitizers, and every
# further such line as long again. Generated, not committed, to keep the tree small.
import json

with open("wide_object.jsonl", "w") as f:
    f.write(json.dumps({"k%d" % i: 1 for i in range(50000)}) + "\n")
