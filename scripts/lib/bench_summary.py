#!/usr/bin/python3
"""Turns Google Benchmark JSON into the project's table and last-line JSON figures.

Usage: bench_summary.py SUITE BENCH.json
"""
import json
import sys


def medians(path, field=None):
    """Median real time per benchmark [us], or the median of a counter or field."""
    data = json.load(open(path))
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        # Names carry options ("BM_X/iterations:1/real_time"): keep the function name and its
        # argument only.
        name = "/".join(p for p in b.get("run_name", b["name"]).split("/")
                        if ":" not in p and p != "real_time")
        if field:
            if field in b:
                out[name] = b[field]
            continue
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        out[name] = b["real_time"] * scale  # microseconds
    return out


def drivers(path):
    rates = medians(path, "bytes_per_second")
    cpu = medians(path, "cpu_fraction")
    rows = [
        ("DES answer parser, valid + garbage", rates["BM_DesParse"] / 1e6, "MB/s"),
        ("rsn_v1 reader codec, valid + garbage", rates["BM_RfidParse"] / 1e6, "MB/s"),
        ("tag memory decode, half corrupted", rates["BM_TagMemoryDecode"] / 1e6, "MB/s"),
        ("50 Hz control loop, both amplifiers", 100.0 * cpu["BM_ControlLoopCpu"], "% of a core"),
    ]
    print("\n%-42s %12s" % ("benchmark (median, one core)", "value"))
    for name, value, unit in rows:
        print("%-42s %9.2f %s" % (name, value, unit))
    print(json.dumps({
        "parse_mb_per_s": round(min(rates["BM_DesParse"], rates["BM_RfidParse"]) / 1e6, 1),
        "des_parse_mb_per_s": round(rates["BM_DesParse"] / 1e6, 1),
        "rfid_parse_mb_per_s": round(rates["BM_RfidParse"] / 1e6, 1),
        "tag_memory_decode_mb_per_s": round(rates["BM_TagMemoryDecode"] / 1e6, 1),
        "control_loop_cpu_pct": round(100.0 * cpu["BM_ControlLoopCpu"], 3),
    }))


def rfid(m):
    fast, naive = m["BM_Update/0"], m["BM_NaiveUpdate/0"]
    table, naive_table = m["BM_Update/1"], m["BM_NaiveUpdate/1"]
    second_simplified, second_table = m["BM_TrackerSecond/0"], m["BM_TrackerSecond/1"]
    rows = [
        ("update, simplified model (100 x 100)", fast, "us"),
        ("naive update, simplified model", naive, "us"),
        ("update, table model (100 x 100)", table, "us"),
        ("naive update, table model", naive_table, "us"),
        ("200 tags, 1 s at 10 Hz, simplified", second_simplified / 1e3, "ms"),
        ("200 tags, 1 s at 10 Hz, table", second_table / 1e3, "ms"),
    ]
    print("\n%-42s %12s" % ("benchmark (median, one core)", "time"))
    for name, value, unit in rows:
        print("%-42s %9.2f %s" % (name, value, unit))
    figures = {
        "update_us": round(fast, 2),
        "naive_update_us": round(naive, 2),
        "speedup_vs_naive": round(naive / fast, 1),
        "table_update_us": round(table, 2),
        "table_speedup_vs_naive": round(naive_table / table, 1),
        # One second of operation costs this many microseconds: percent of one core.
        "cpu_200_tags_10hz_pct": round(100.0 * second_simplified / 1e6, 2),
        "cpu_200_tags_10hz_table_pct": round(100.0 * second_table / 1e6, 2),
    }
    print(json.dumps(figures))


def sim(path):
    m = medians(path)
    render_ms = m["BM_RenderStereoPair"] / 1e3
    print("\n%-42s %12s" % ("benchmark (median, one core)", "time"))
    print("%-42s %9.2f ms" % ("stereo pair 640 x 480, corridor", render_ms))
    print("%-42s %9.2f us" % ("corridor scene at a time", m["BM_BuildScene"]))
    print(json.dumps({"render_ms": round(render_ms, 2),
                      "build_scene_us": round(m["BM_BuildScene"], 1)}))


def perception(path):
    m = medians(path)
    full, roi2, roi3 = m["BM_ColourBlobs/0"], m["BM_ColourBlobs/2"], m["BM_ColourBlobs/3"]
    step2, step3 = m["BM_PerceptionStep/2/1"] / 1e3, m["BM_PerceptionStep/3/1"] / 1e3
    half2, half3 = m["BM_PerceptionStep/2/2"] / 1e3, m["BM_PerceptionStep/3/2"] / 1e3
    people = [m["BM_PeopleStep/%d" % i] / 1e3 for i in range(3)]
    hog = [m["BM_HogFullFrame/%d" % i] / 1e3 for i in range(3)]
    print("\n%-52s %12s" % ("benchmark (median, one core)", "time"))
    print("%-52s %9.1f us" % ("HSV + morphology + labelling, full 640 x 480", full))
    print("%-52s %9.1f us" % ("the same on the chair's ROI, chair 2 m ahead", roi2))
    print("%-52s %9.1f us" % ("the same on the chair's ROI, chair 3 m ahead", roi3))
    print("%-52s %9.1f ms" % ("perception step, one obstacle 2 m ahead", step2))
    print("%-52s %9.1f ms" % ("perception step, one obstacle 3 m ahead", step3))
    print("%-52s %9.1f ms" % ("the same, stereo at half resolution, 2 m", half2))
    print("%-52s %9.1f ms" % ("the same, stereo at half resolution, 3 m", half3))
    for i in range(3):
        print("%-52s %9.1f ms" % ("people: ours on the tag's ROI, frame %d" % (i + 1), people[i]))
        print("%-52s %9.1f ms" % ("people: HOG on the full frame, frame %d" % (i + 1), hog[i]))
    print(json.dumps({"roi_speedup": round(full / roi2, 2), "roi_speedup_3m": round(full / roi3, 2),
                      "frame_ms": round(step2, 2), "frame_ms_3m": round(step3, 2),
                      "frame_ms_half_res": round(half2, 2), "frame_ms_half_res_3m": round(half3, 2),
                      "people_ms": round(sum(people) / 3, 2), "hog_ms": round(sum(hog) / 3, 2),
                      "human_vs_hog_speedup": round(sum(hog) / sum(people), 2)}))


def navigation(path):
    m = medians(path)
    route_ms = m["BM_ShortestRoute10k"] / 1e3
    pose_ms = m["BM_LeastSquaresPose"] / 1e3
    closed_form_ms = m["BM_ClosedFormPose"] / 1e3
    print("\n%-52s %12s" % ("benchmark (median, one core)", "time"))
    print("%-52s %9.3f ms" % ("shortest route, 10,000 nodes, corner to corner", route_ms))
    if "BM_BuildMap10k" in m:
        print("%-52s %9.3f ms" % ("building that map", m["BM_BuildMap10k"] / 1e3))
    print("%-52s %9.2f us" % ("pose, least squares, 4 bearings + 4 ranges", pose_ms * 1e3))
    print("%-52s %9.2f us" % ("pose, the paper's closed form", closed_form_ms * 1e3))
    figures = {"route_ms_10k": round(route_ms, 3), "pose_ms": round(pose_ms, 6),
               "closed_form_ms": round(closed_form_ms, 6)}
    # The avoidance benchmark lives in another file of the same executable; absent until built.
    if "BM_LocalAvoidancePlan" in m:
        avoid_ms = m["BM_LocalAvoidancePlan"] / 1e3
        print("%-52s %9.2f ms" % ("one local avoidance plan", avoid_ms))
        figures["avoid_ms"] = round(avoid_ms, 2)
    print(json.dumps(figures))


if __name__ == "__main__":
    if sys.argv[1] == "drivers":
        drivers(sys.argv[2])
    elif sys.argv[1] == "sim":
        sim(sys.argv[2])
    elif sys.argv[1] == "perception":
        perception(sys.argv[2])
    elif sys.argv[1] == "navigation":
        navigation(sys.argv[2])
    else:
        {"rfid": rfid}[sys.argv[1]](medians(sys.argv[2]))
