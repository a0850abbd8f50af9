#!/bin/sh
# CLI test of the JSON readers on malformed values: every one is bad input (exit 3)
# whose message names the file and the key, never exit 1 "internal error" from a
# parser exception (a number overflow such as 1e999, a nested array where an integer
# belongs, a string where a number belongs, an array as a diameter).
# Usage: cli_json_inputs_test.sh HOIKIT TMPDIR
set -u
hoikit=$1
tmp=$2
rm -rf "$tmp"
mkdir -p "$tmp"
. "$(dirname "$0")/cli_test_lib.sh"

bad() {  # bad FILE KEY command...: exit 3, stderr names FILE and KEY, no internal error
  file=$1
  key=$2
  shift 2
  expect 3 "$@"
  grep -q "internal error" "$tmp/err" && fail "internal error: $(cat "$tmp/err")"
  grep -q -F -- "$file" "$tmp/err" || fail "stderr lacks '$file': $(cat "$tmp/err")"
  grep -q -F -- "$key" "$tmp/err" || fail "stderr lacks '$key': $(cat "$tmp/err")"
}

# 21 keypoints [x, y, z] with the given x.
kp() {
  s="["
  for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do s="$s[$1,0,0],"; done
  echo "$s[$1,0,0]]"
}
k=$(kp 0.1)

# --- Evaluation hand files: a number overflow is not valid JSON (exit 3, file named).
echo "{\"frames\": [{\"keypoints\": $k}]}" >"$tmp/hand_gt.json"
expect 0 "$hoikit" eval hand --format hoikit --pred "$tmp/hand_gt.json" --gt "$tmp/hand_gt.json"
echo "{\"frames\": [{\"keypoints\": $(kp 1e999)}]}" >"$tmp/hand_overflow.json"
bad "$tmp/hand_overflow.json" "not valid JSON" \
  "$hoikit" eval hand --format hoikit --pred "$tmp/hand_overflow.json" --gt "$tmp/hand_gt.json"
echo "{\"frames\": [{\"keypoints\": [[\"a\",0,0]]}]}" >"$tmp/hand_string.json"
bad "$tmp/hand_string.json" "frames[0].keypoints[0]" \
  "$hoikit" eval hand --format hoikit --pred "$tmp/hand_string.json" --gt "$tmp/hand_gt.json"

# --- The fields file: overflow, a nested array as frame, a string as a distance.
echo '{"frames": [{"frame": 0, "fields": {"rt": [0.1, 0.2]}}]}' >"$tmp/fields.json"
expect 0 "$hoikit" eval fields --pred "$tmp/fields.json" --gt "$tmp/fields.json"
echo '{"frames": [{"frame": 0, "fields": {"rt": [1e999, 0.2]}}]}' >"$tmp/f_overflow.json"
bad "$tmp/f_overflow.json" "not valid JSON" \
  "$hoikit" eval fields --pred "$tmp/f_overflow.json" --gt "$tmp/fields.json"
echo '{"frames": [{"frame": [[0]], "fields": {"rt": [0.1]}}]}' >"$tmp/f_frame.json"
bad "$tmp/f_frame.json" "frames[0].frame" \
  "$hoikit" eval fields --pred "$tmp/f_frame.json" --gt "$tmp/fields.json"
echo '{"frames": [{"frame": 0, "fields": {"rt": ["near"]}}]}' >"$tmp/f_string.json"
bad "$tmp/f_string.json" "frames[0].fields.rt[0]" \
  "$hoikit" eval fields --pred "$tmp/f_string.json" --gt "$tmp/fields.json"
echo '{"frames": [{"frame": 0, "fields": {"rt": 0.1}}]}' >"$tmp/f_scalar.json"
bad "$tmp/f_scalar.json" "frames[0].fields.rt" \
  "$hoikit" eval fields --pred "$tmp/f_scalar.json" --gt "$tmp/fields.json"

# --- BOP: scene_gt.json with a string for a number, models_info.json with an array as
# diameter, an overflow in either.
mkdir -p "$tmp/models"
cat >"$tmp/models/obj_000001.ply" <<'PLY'
ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
end_header
0 0 0
10 0 0
0 10 0
PLY
echo '{"1": {"diameter": 14.1}}' >"$tmp/models/models_info.json"
echo 'scene_id,im_id,obj_id,score,R,t,time' >"$tmp/pred.csv"
echo '1,0,1,1,1 0 0 0 1 0 0 0 1,0 0 500,-1' >>"$tmp/pred.csv"
R='[1, 0, 0, 0, 1, 0, 0, 0, 1]'
echo "{\"0\": [{\"cam_R_m2c\": $R, \"cam_t_m2c\": [0, 0, 500], \"obj_id\": 1}]}" \
  >"$tmp/scene_gt.json"
obj="eval object --pred $tmp/pred.csv --models $tmp/models --scene-id 1"
expect 0 "$hoikit" $obj --gt "$tmp/scene_gt.json"
echo "{\"0\": [{\"cam_R_m2c\": $R, \"cam_t_m2c\": [0, \"0\", 500], \"obj_id\": 1}]}" \
  >"$tmp/gt_string.json"
bad "$tmp/gt_string.json" "0[0].cam_t_m2c[1]" "$hoikit" $obj --gt "$tmp/gt_string.json"
echo "{\"0\": [{\"cam_R_m2c\": $R, \"cam_t_m2c\": [0, 0, 500], \"obj_id\": \"1\"}]}" \
  >"$tmp/gt_id.json"
bad "$tmp/gt_id.json" "0[0].obj_id" "$hoikit" $obj --gt "$tmp/gt_id.json"
echo "{\"0\": {\"cam_R_m2c\": $R}}" >"$tmp/gt_object.json"
bad "$tmp/gt_object.json" "0" "$hoikit" $obj --gt "$tmp/gt_object.json"
echo "{\"0\": [{\"cam_R_m2c\": $R, \"cam_t_m2c\": [0, 0, 1e999], \"obj_id\": 1}]}" \
  >"$tmp/gt_overflow.json"
bad "$tmp/gt_overflow.json" "not valid JSON" "$hoikit" $obj --gt "$tmp/gt_overflow.json"
echo '{"1": {"diameter": [14.1]}}' >"$tmp/models/models_info.json"
bad "$tmp/models/models_info.json" "1.diameter" "$hoikit" $obj --gt "$tmp/scene_gt.json"
echo '{"1": [14.1]}' >"$tmp/models/models_info.json"
bad "$tmp/models/models_info.json" "1" "$hoikit" $obj --gt "$tmp/scene_gt.json"

# --- A hands-mono session whose truth has a palm centre of two coordinates (once a
# std::out_of_range, exit 1).
mono="--subjects 1 --frames-per-distance 1 --distances-cm 30 --fit-frames 20 --calibration-frames 20"
expect 0 "$hoikit" simulate --quiet hands-mono --out "$tmp/mono" $mono
truth="$tmp/mono/ground_truth/fit.jsonl"
sed '1s/"palm_in_cam_m":\[[^]]*\]/"palm_in_cam_m":[0.1,0.2]/' "$truth" >"$tmp/fit.jsonl"
mv "$tmp/fit.jsonl" "$truth"
grep -q -F '"palm_in_cam_m":[0.1,0.2]' "$truth" || fail "the truth was not edited"
bad "$truth" "palm_in_cam_m" "$hoikit" range eval --quiet "$tmp/mono"

echo "cli json inputs: ok"
