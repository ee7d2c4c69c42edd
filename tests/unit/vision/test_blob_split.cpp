// The stages of BlobSplitter::cut (blob_split_stages.h) on hand-built column
// profiles. Most use a level camera (tilt 0, hfov 90°): f = 320 px, cy = 240,
// camera 0.15 m above the floor, so the floor seen at row boundary y lies
// 0.15·320 / (y − 240) = 48 / (y − 240) m ahead, a point at height z and
// distance d appears at row 240 + 320·(0.15 − z) / d, and a 0.10 m cylinder
// whose front is d ahead is 320·0.10 / (d + 0.05) = 32 / (d + 0.05) px wide
// on the image's middle column (320).
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "vision/blob_split_stages.h"

using namespace robocop::vision;

namespace {

using Cuts = std::vector<std::size_t>;

ColumnProfiles make_profiles(std::vector<int> top, std::vector<int> bottom, int y0, int rows, double origin = 0.0) {
  ColumnProfiles p;
  p.top = std::move(top);
  p.bottom = std::move(bottom);
  p.top_clipped.assign(p.top.size(), 0);
  p.y0 = y0;
  p.rows = rows;
  p.origin = origin;
  return p;
}

// Every column from y0 to `bottom`.
ColumnProfiles flat_profiles(std::size_t width, int y0, int bottom, double origin = 0.0) {
  return make_profiles(std::vector<int>(width, y0), std::vector<int>(width, bottom), y0, bottom - y0 + 1, origin);
}

CameraModel level_camera() {
  CameraModel camera;  // 640×480, 0.15 m high, 0.25 × 0.10 m cylinders
  camera.hfov_deg = 90.0;
  camera.tilt_deg = 0.0;
  return camera;
}

}  // namespace

TEST(BlobSplit, ExtentSpansFilledColumnsOnly) {
  // Column 1 is empty (bottom < top); columns 0 and 2 reach rows 104..130 and 100..120.
  const ColumnProfiles p = make_profiles({104, 150, 100}, {130, 99, 120}, 100, 50);
  const ColumnExtent all = p.extent(0, 3);
  EXPECT_EQ(all.top, 100);
  EXPECT_EQ(all.bottom, 130);
  // Only the empty column: the empty extent {y0 + rows, y0 − 1} = {150, 99}.
  const ColumnExtent none = p.extent(1, 2);
  EXPECT_EQ(none.top, 150);
  EXPECT_EQ(none.bottom, 99);
  // Past the profile's end the range is clipped.
  EXPECT_EQ(p.extent(2, 10).bottom, 120);
}

TEST(BlobSplit, StepJumpIsTwoPixelsOrTwoPercentOfTheHeight) {
  EXPECT_EQ(step_jump_px(50), 2);   // 0.02·50 = 1 → at least 2
  EXPECT_EQ(step_jump_px(149), 2);  // 0.02·149 = 2.98 → 2
  EXPECT_EQ(step_jump_px(300), 6);  // 0.02·300 = 6
}

TEST(BlobSplit, StepCutsWhereBottomOrUncutTopJumps) {
  // Rows 100..149 (jump 2 px). Bottom steps 140 → 143 at column 3 (3 > 2: cut)
  // and 143 → 145 at column 6 (2: no cut); the top steps 100 → 106 at column
  // 5 (cut); column 8 is empty, so its step is no cut.
  ColumnProfiles p = make_profiles({100, 100, 100, 100, 100, 106, 106, 106, 150},
                                   {140, 140, 140, 143, 143, 143, 145, 145, 99}, 100, 50);
  Cuts cuts{0};
  find_step_cuts(p, step_jump_px(p.rows), cuts);
  EXPECT_EQ(cuts, (Cuts{0, 3, 5}));
  // A top bordering clipped pixels is no silhouette: its step does not cut.
  p.top_clipped[4] = 1;
  cuts = {0};
  find_step_cuts(p, step_jump_px(p.rows), cuts);
  EXPECT_EQ(cuts, (Cuts{0, 3}));
  // Nor does a top cut by the image's top (row 0).
  p.top_clipped[4] = 0;
  p.top[4] = 0;
  cuts = {0};
  find_step_cuts(p, step_jump_px(p.rows), cuts);
  EXPECT_EQ(cuts, (Cuts{0, 3}));
}

TEST(BlobSplit, FirmCutWhereTopAndFootStepTogetherPastTheArcs) {
  const CameraModel camera = level_camera();
  // Columns 0–2 (farther) and 4–6 (nearer), column 3 between. The nearer foot
  // ends on row 287: floor boundary 288, 48 / (288 − 240) = 1.0 m. Its foot
  // arc from front to axis: 48/1.0 − 48/1.05 = 2.29 rows; its rim arc
  // (z = 0.25): 32/1.0 − 32/1.05 = 1.52 rows. A drop of 3 rows and a rise of
  // 2 exceed both.
  auto profiles_with = [](int left_top, int left_bottom) {
    return make_profiles({left_top, left_top, left_top, 209, 208, 208, 208},
                         {left_bottom, left_bottom, left_bottom, 286, 287, 287, 287}, 200, 100);
  };
  Cuts firm;
  find_firm_cuts(profiles_with(210, 284), camera, firm);
  EXPECT_EQ(firm, (Cuts{3}));
  find_firm_cuts(profiles_with(210, 285), camera, firm);  // drop 2 < 2.29
  EXPECT_TRUE(firm.empty());
  find_firm_cuts(profiles_with(209, 284), camera, firm);  // rise 1 < 1.52
  EXPECT_TRUE(firm.empty());
  find_firm_cuts(profiles_with(206, 284), camera, firm);  // the nearer top lower: not nearer on both ends
  EXPECT_TRUE(firm.empty());
  ColumnProfiles bent = profiles_with(210, 284);
  bent.top[1] = 211;  // the left side not flat
  find_firm_cuts(bent, camera, firm);
  EXPECT_TRUE(firm.empty());
  ColumnProfiles clipped = profiles_with(210, 284);
  clipped.top_clipped[5] = 1;
  find_firm_cuts(clipped, camera, firm);
  EXPECT_TRUE(firm.empty());
}

TEST(BlobSplit, EdgeBandIsTheMiddleHalfAtMost48RowsApart) {
  // Rows 100..139: the middle half 110..129, every row (20 / 48 = 0 → stride 1).
  const EdgeBand small = edge_band(100, 40);
  EXPECT_EQ(small.row0, 110);
  EXPECT_EQ(small.row1, 130);
  EXPECT_EQ(small.stride, 1);
  // Rows 100..299: 150..249, every 100 / 48 = 2nd row.
  const EdgeBand tall = edge_band(100, 200);
  EXPECT_EQ(tall.row0, 150);
  EXPECT_EQ(tall.row1, 250);
  EXPECT_EQ(tall.stride, 2);
}

TEST(BlobSplit, EdgeCutsWhereMostVotingRowsStep) {
  // Rows 100..139, band 110..129: 20 voting rows in every column, so a cut
  // needs votes[k] + max(votes[k − 1], votes[k + 1]) / 2 >= 20·0.5 = 10.
  const ColumnProfiles p = flat_profiles(12, 100, 139);
  const EdgeBand band = edge_band(p.y0, p.rows);
  Cuts cuts{0};
  // Column 4: 8 + 4/2 = 10 → cut; column 5: 4 + 8/2 = 8 → none; column 8:
  // 9 + 0 → none.
  find_edge_cuts(p, std::vector<int>{0, 0, 0, 0, 8, 4, 0, 0, 9, 0, 0, 0}, band, 0.5, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 4}));
  // The neighbour counts half: 7 + 4/2 = 9 < 10.
  cuts = {0};
  find_edge_cuts(p, std::vector<int>{0, 0, 0, 0, 7, 4, 0, 0, 0, 0, 0, 0}, band, 0.5, cuts);
  EXPECT_EQ(cuts, (Cuts{0}));
  // Columns 4 and 6 both reach 10, but 6 − 4 = 2 < 3 columns apart.
  cuts = {0};
  find_edge_cuts(p, std::vector<int>{0, 0, 0, 0, 10, 0, 10, 0, 0, 0, 0, 0}, band, 0.5, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 4}));
  // Column 9 counts 9 + 10/2 = 14 votes but is no local maximum (9 < 10);
  // column 10 lies too near the profile's end (only k + 2 < 12 are tried).
  cuts = {0};
  find_edge_cuts(p, std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 0, 9, 10, 0}, band, 0.5, cuts);
  EXPECT_EQ(cuts, (Cuts{0}));
}

TEST(BlobSplit, EdgeCutsNeedFourCommonVotingRows) {
  // Columns 3 and 4 overlap the band 110..129 on rows 126..129 (4 rows: votes
  // counted) in the first profile and on 127..129 (3 rows: skipped) in the second.
  ColumnProfiles p = flat_profiles(8, 100, 139);
  p.top[3] = p.top[4] = 126;
  Cuts cuts{0};
  const std::vector<int> votes{0, 0, 0, 0, 4, 0, 0, 0};  // 4 >= 4·0.5
  find_edge_cuts(p, votes, edge_band(p.y0, p.rows), 0.5, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 4}));
  p.top[3] = p.top[4] = 127;
  cuts = {0};
  find_edge_cuts(p, votes, edge_band(p.y0, p.rows), 0.5, cuts);
  EXPECT_EQ(cuts, (Cuts{0}));
}

TEST(BlobSplit, PartDistanceFromFootElseTop) {
  const CameraModel camera = level_camera();
  // Foot on row 287: 48 / 48 = 1.0 m.
  EXPECT_NEAR(*part_distance(flat_profiles(4, 200, 287), camera, 0, 4), 1.0, 1e-9);
  // Foot on the image's last row (479): from the top at row 208, whose
  // rim (z = 0.25) lies 320·0.10 / d = 240 − 208 = 32 rows above the centre:
  // d = 1.0 m.
  EXPECT_NEAR(*part_distance(flat_profiles(4, 208, 479), camera, 0, 4), 1.0, 1e-9);
  // Cut at the top and the bottom: no distance.
  EXPECT_FALSE(part_distance(flat_profiles(4, 0, 479), camera, 0, 4).has_value());
}

TEST(BlobSplit, JoinsPartsThatFitOneCylinder) {
  const CameraModel camera = level_camera();
  const TargetOptions options;  // same_distance_tol 0.06, width_tol 0.25
  // Foot on row 287 (1.0 m): a cylinder is 32 / 1.05 = 30.48 px wide, so
  // joined parts may span 30.48·1.25 + 2 = 40.1 columns. Origin 300 puts the
  // 40 columns' middle on column 320.
  Cuts cuts{0, 20, 40};
  join_one_cylinder_parts(flat_profiles(40, 200, 287, 300.0), camera, options, {}, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 40}));
  // 41 columns are too wide for one.
  cuts = {0, 20, 41};
  join_one_cylinder_parts(flat_profiles(41, 200, 287, 299.5), camera, options, {}, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 20, 41}));
  // A firm cut is never joined.
  cuts = {0, 20, 40};
  join_one_cylinder_parts(flat_profiles(40, 200, 287, 300.0), camera, options, Cuts{20}, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 20, 40}));
}

TEST(BlobSplit, JoinsOnlyPartsAtOneDistance) {
  const CameraModel camera = level_camera();
  const TargetOptions options;
  // Left foot on row 287 (48/48 = 1.0 m); right foot on row 289 (48/50 = 0.96
  // m, |ln(1/0.96)| = 0.041 < 0.06: joined) or on row 290 (48/51 = 0.941 m,
  // ln(51/48) = 0.061 > 0.06: kept).
  for (const auto& [right_bottom, joined] : {std::pair{289, true}, std::pair{290, false}}) {
    ColumnProfiles p = flat_profiles(40, 200, 287, 300.0);
    for (std::size_t k = 20; k < 40; ++k) p.bottom[k] = right_bottom;
    Cuts cuts{0, 20, 40};
    join_one_cylinder_parts(p, camera, options, {}, cuts);
    EXPECT_EQ(cuts, joined ? (Cuts{0, 40}) : (Cuts{0, 20, 40})) << "right foot on row " << right_bottom;
  }
}

TEST(BlobSplit, DeepestNotchBetweenTwoFootArcs) {
  // Columns 0..9, searched in the middle three fifths [2, 8). Depth of k:
  // min(max bottom left of k, max bottom right of k) − bottom[k]:
  // k = 3: min(210, 211) − 208 = 2; k = 4: 210 − 204 = 6 (deepest);
  // k = 5: 210 − 206 = 4; k = 2, 6, 7: negative.
  ColumnProfiles p = flat_profiles(10, 150, 200);
  p.bottom = {200, 205, 210, 208, 204, 206, 211, 209, 203, 200};
  SplitScratch scratch;
  EXPECT_EQ(deepest_notch(p, 0, 10, true, scratch), 4u);
  EXPECT_EQ(deepest_notch(p, 0, 10, false, scratch), 0u);  // not searched
  // A notch of 1 row is no notch: k = 4 at 209 leaves depths of 1 at most.
  p.bottom = {200, 205, 210, 210, 209, 210, 210, 209, 203, 200};
  EXPECT_EQ(deepest_notch(p, 0, 10, true, scratch), 0u);
}

TEST(BlobSplit, NearestWindowHoldsTheNearestCylindersColumns) {
  // Rows 195..290 (96 rows: tolerance max(2, 0.03·96 = 2.88 → 2) rows). Columns
  // 0..19 farther (rows 200..285), 20..51 nearer (rows 195..290): the
  // nearest's columns reach row 288 or lower and row 197 or higher: 20..51.
  ColumnProfiles p = flat_profiles(52, 195, 290);
  for (std::size_t k = 0; k < 20; ++k) {
    p.top[k] = 200;
    p.bottom[k] = 285;
  }
  SplitScratch scratch;
  EXPECT_EQ(nearest_window(p, 0, 52, 32, scratch), 20u);  // columns 20..51, all 32 of them
  // Of equal windows the first: a window of 10 finds 10 nearest columns from 20 on.
  EXPECT_EQ(nearest_window(p, 0, 52, 10, scratch), 20u);
}

TEST(BlobSplit, WidePartCutAtItsNotch) {
  const CameraModel camera = level_camera();
  const TargetOptions options;  // split_width_tol 0
  // Two cylinders of 30 columns with feet on row 287 (1.0 m, 30.48 px wide),
  // origin 290 (middle on column 320): 60 > 30.48 + 2 columns, and 60 >=
  // 1.6·30.48 = 48.8 asks for a notch. Foot arcs 284/286/287/286/284 over
  // 4/5/12/5/4 columns; column 29 on row 283 is the deepest notch (287 −
  // 283 = 4). The parts [0, 29) and [29, 60) then fit (29 and 31 <= 30.5 + 2).
  ColumnProfiles p = flat_profiles(60, 200, 287, 290.0);
  const std::vector<int> arc{284, 284, 284, 284, 286, 286, 286, 286, 286, 287, 287, 287, 287, 287, 287,
                             287, 287, 287, 287, 287, 287, 286, 286, 286, 286, 286, 284, 284, 284, 284};
  for (std::size_t k = 0; k < 60; ++k) p.bottom[k] = arc[k % 30];
  p.bottom[29] = 283;
  SplitScratch scratch;
  Cuts cuts{0, 60};
  split_wide_parts(p, camera, options, scratch, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 29, 60}));
}

TEST(BlobSplit, WidePartWithoutNotchPeelsTheNearest) {
  const CameraModel camera = level_camera();
  const TargetOptions options;
  // The profile of NearestWindowHoldsTheNearestCylindersColumns, origin 294
  // (middle on column 320). Lowest foot row 290: 48/51 = 0.941 m, a cylinder
  // 32 / 0.991 = 32.28 px: 52 columns are too wide, no column lies 2 rows
  // above the bottoms on both its sides, so the nearest is peeled: window of
  // lround(32.28) = 32 columns from 20, cut at 20 (its end is the part's).
  ColumnProfiles p = flat_profiles(52, 195, 290, 294.0);
  for (std::size_t k = 0; k < 20; ++k) {
    p.top[k] = 200;
    p.bottom[k] = 285;
  }
  SplitScratch scratch;
  Cuts cuts{0, 52};
  split_wide_parts(p, camera, options, scratch, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 20, 52}));
  // A part that fits one cylinder is left alone: 32 columns of the nearer one.
  ColumnProfiles one = flat_profiles(32, 195, 290, 304.0);
  cuts = {0, 32};
  split_wide_parts(one, camera, options, scratch, cuts);
  EXPECT_EQ(cuts, (Cuts{0, 32}));
}
