// Workspace analysis (workspace/workspace.hpp) against closed forms.
//
// Planar 2R arm, link lengths l1 and l2, both joints unlimited. The tool point covers the
// annulus |l1 - l2| <= r <= l1 + l2 (joint 2 sets r^2 = l1^2 + l2^2 + 2 l1 l2 cos q2, joint 1
// turns it), whose area is pi ((l1 + l2)^2 - (l1 - l2)^2) = 4 pi l1 l2.
//
// Its position Jacobian is a rotation by q1 times a matrix of q2 alone, so the indices depend
// on q2 only: J^T J = [[l1^2 + l2^2 + 2 l1 l2 c2, l2^2 + l1 l2 c2], [l2^2 + l1 l2 c2, l2^2]],
// trace t = l1^2 + 2 l2^2 + 2 l1 l2 c2 and determinant (l1 l2 s2)^2, so
// sigma_{1,2}^2 = (t +- sqrt(t^2 - 4 (l1 l2 s2)^2)) / 2 and 1/CN = sigma_2 / sigma_1. The GCI
// over joint space is (1/2pi) integral over q2 of 1/CN; weighted by the workspace's volume
// element |det J| = l1 l2 |s2| it is integral |s2| / CN dq2 / integral |s2| dq2. Both integrands
// are even in q2 and smooth on [0, pi]: Simpson's rule there.
//
// Planar 3R arm, lengths l1, l2, l3: a point p is dexterous (reached with every orientation of
// the last link) when the circle of radius l3 about p, where the wrist must then be, lies in
// the 2R annulus |l1 - l2| <= r <= l1 + l2: |p| + l3 <= l1 + l2 and ||p| - l3| >= |l1 - l2|.
// With (1, 0.5, 0.2) that is the annulus 0.7 <= |p| <= 1.3 (area 1.2 pi); with (1, 1, 0.5) the
// disc |p| <= 1.5 (area 2.25 pi).
//
// Spatial elbow arm (the thesis' robot A with the last link shortened to 2 m): the shoulder is
// at the origin, joint 1 turns about z, joints 2 and 3 form a planar 3 m + 2 m arm; the tool
// point covers the shell 1 <= r <= 5, of volume 4/3 pi (5^3 - 1^3).
//
// The GCI in design runs: for the 2R arm with l1 = 1 the joint-space GCI is a function of
// r = l2 alone, G(r) = (1/pi) integral_0^pi 1/CN(1, r, q2) dq2, which the quadrature gives on a
// grid; a run whose only fitness term is the GCI must end near its maximum.

#include "workspace/workspace.hpp"

#include "design/design_service.hpp"
#include "design/evaluation.hpp"
#include "design/fitness.hpp"
#include "io/design_json.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <numbers>

namespace ms::test {
namespace {

using std::numbers::pi;

/// 1/CN of the planar 2R arm at q2 (the derivation above).
double inverseCn2R(double l1, double l2, double q2) {
  const double t = l1 * l1 + 2 * l2 * l2 + 2 * l1 * l2 * std::cos(q2);
  const double det = std::pow(l1 * l2 * std::sin(q2), 2);
  const double root = std::sqrt(std::max(t * t - 4 * det, 0.0));
  const double s1 = std::sqrt((t + root) / 2), s2 = std::sqrt(std::max((t - root) / 2, 0.0));
  return s2 / s1;
}

/// Simpson's rule of f over [a, b] with `n` (even) intervals.
template <typename F> double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i)
    s += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return s * h / 3.0;
}

TEST(Workspace, PlanarTwoLinkAreaIsTheAnnulus) {
  const double l1 = 1.0, l2 = 0.6;
  WorkspaceOptions o;
  o.rows = planeRows();
  o.samples = 200000;
  o.resolution = (l1 + l2) / 100;
  const WorkspaceResult r = analyzeWorkspace(planar2R(l1, l2), o);
  EXPECT_EQ(r.dimensions, 2);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.samples, 200000);
  const double exact = 4 * pi * l1 * l2;
  EXPECT_LE(r.volumeLower, exact);
  EXPECT_GE(r.volumeUpper, exact);
  EXPECT_NEAR(r.volume, exact, 0.02 * exact);
  // The bounding box is the outer circle's.
  EXPECT_NEAR(r.bounds.max().x(), l1 + l2, 1e-3);
  EXPECT_NEAR(r.bounds.min().y(), -(l1 + l2), 1e-3);
}

TEST(Workspace, AResolutionMustFitTheCellIndexAndTheWorkspace) {
  // planar2R(1, 0.6): every tool point within 1.6 m of the origin (its base is there), so the
  // finest cell is 2 * 1.6 / (2^20 - 1) m and the coarsest 4 * 1.6 m.
  const Robot arm = planar2R(1.0, 0.6);
  const double reach = lengthScale(arm);
  const double finest = 2.0 * reach / ((1 << 20) - 1), coarsest = 4.0 * reach;
  WorkspaceOptions o;
  o.rows = planeRows();
  o.samples = 2000;
  for (const double refused : {1e-300, 0.99 * finest, 1.01 * coarsest, 1e300}) {
    o.resolution = refused;
    EXPECT_THROW(analyzeWorkspace(arm, o), std::invalid_argument) << refused;
  }
  for (const double kept : {1.01 * finest, coarsest}) {
    o.resolution = kept;
    const WorkspaceResult r = analyzeWorkspace(arm, o);
    EXPECT_TRUE(std::isfinite(r.volume) && r.volume > 0.0) << kept << ": " << r.volume;
    EXPECT_LE(r.volumeLower, r.volumeUpper);
  }
}

TEST(Workspace, PlanarTwoLinkGciMatchesTheQuadratureWithinItsInterval) {
  const double l1 = 1.0, l2 = 0.6;
  const double joint = simpson([&](double q) { return inverseCn2R(l1, l2, q); }, 0, pi, 20000) / pi;
  const double volume =
      simpson([&](double q) { return std::sin(q) * inverseCn2R(l1, l2, q); }, 0, pi, 20000) / 2.0;
  WorkspaceOptions o;
  o.rows = planeRows();
  o.samples = 8 * 16384;
  const WorkspaceResult r = analyzeWorkspace(planar2R(l1, l2), o);
  EXPECT_NEAR(r.gciJoint.value, joint, r.gciJoint.halfWidth);
  EXPECT_NEAR(r.gciVolume.value, volume, r.gciVolume.halfWidth);
  // The intervals are tight enough to say something.
  EXPECT_LT(r.gciJoint.halfWidth, 1e-3 * joint);
  EXPECT_LT(r.gciVolume.halfWidth, 1e-3 * volume);
  EXPECT_EQ(r.volumeWeighting, "|det J| (square task Jacobian)");
  // 1/CN's mean is the joint-space GCI; the median of CN is 1 over 1/CN's median.
  EXPECT_EQ(r.quantities[6].mean.value, r.gciJoint.value);
  EXPECT_NEAR(r.quantities[0].percentiles[2] * r.quantities[6].percentiles[2], 1.0, 1e-3);
  EXPECT_GE(r.quantities[6].min, 0.0);
  EXPECT_LE(r.quantities[6].max, 1.0);
}

TEST(Workspace, TheIntervalShrinksAsOneOverRootNWithRandomReplicas) {
  const Robot arm = planar2R(1.0, 0.6);
  WorkspaceOptions o;
  o.rows = planeRows();
  o.sequence = SampleSequence::Random;
  o.replicas = 32;
  o.samples = 32 * 1024;
  const double small = analyzeWorkspace(arm, o).gciJoint.halfWidth;
  o.samples *= 16;
  const WorkspaceResult large = analyzeWorkspace(arm, o);
  // 16 times the samples: a quarter of the width, within the spread of 32-replica estimates.
  EXPECT_GT(small / large.gciJoint.halfWidth, 2.5);
  EXPECT_LT(small / large.gciJoint.halfWidth, 6.5);
  // Scrambled Sobol points do better than random ones on the same budget.
  o.sequence = SampleSequence::Sobol;
  EXPECT_LT(analyzeWorkspace(arm, o).gciJoint.halfWidth, large.gciJoint.halfWidth);
}

Robot planar3R(double l1, double l2, double l3) {
  Robot r = planar2R(l1, l2);
  Joint j;
  j.a = l3;
  r.joints.push_back(j);
  r.links.push_back(Link{});
  r.name = "planar-3r";
  return r;
}

TEST(Workspace, PlanarThreeLinkDexterousAreaIsTheAnnulusOrTheDisc) {
  struct Case {
    double l1, l2, l3, inner, outer;
  };
  for (const Case& c : {Case{1.0, 0.5, 0.2, 0.7, 1.3}, Case{1.0, 1.0, 0.5, 0.0, 1.5}}) {
    SCOPED_TRACE(std::to_string(c.l1) + ", " + std::to_string(c.l2) + ", " + std::to_string(c.l3));
    const Robot arm = planar3R(c.l1, c.l2, c.l3);
    WorkspaceOptions o;
    o.rows = planeRows();
    o.samples = 400000;
    o.resolution = 0.02;
    const WorkspaceResult reach = analyzeWorkspace(arm, o);
    ASSERT_EQ(reach.dimensions, 2);
    DexterityOptions d;
    d.orientations = planarOrientations(36);
    d.rows = planeRows();
    d.rows.set(ComponentMask::Yaw);
    const DexterityResult dex = dexterousWorkspace(arm, reach, d);
    EXPECT_TRUE(dex.complete);
    EXPECT_EQ(dex.testedCells, reach.occupiedCells);
    EXPECT_EQ(dex.numericSolves, 0); // x, y, yaw of a planar 3R arm: closed form
    const double exact = pi * (c.outer * c.outer - c.inner * c.inner);
    EXPECT_LE(dex.volumeLower, exact);
    EXPECT_GE(dex.volumeUpper, exact);
    EXPECT_NEAR(dex.volume, exact, 0.03 * exact);
    // Every dexterous cell centre is in the closed-form region (within a cell and the 36
    // orientations' spacing, l3 (1 - cos 5 deg)).
    for (const std::int64_t key : dex.cells) {
      const double r = workspaceCellCentre(reach, key).norm();
      EXPECT_LE(r, c.outer + 0.03);
      EXPECT_GE(r, c.inner - 0.03);
    }
  }
}

TEST(Workspace, ASpatialArmsDexterousSetLiesInItsReachableSet) {
  const Robot puma = loadPreset("puma560.json");
  WorkspaceOptions o;
  o.samples = 100000;
  o.resolution = 0.12;
  const WorkspaceResult reach = analyzeWorkspace(puma, o);
  DexterityOptions d;
  d.orientations = coneOrientations(Eigen::Vector3d(0, 0, -1), 0.5, 6); // tool down, +-29 deg
  const DexterityResult dex = dexterousWorkspace(puma, reach, d);
  EXPECT_EQ(d.orientations.size(), 7u);
  EXPECT_GT(dex.dexterousCells, 0);
  EXPECT_LT(dex.dexterousCells, reach.occupiedCells);
  EXPECT_GT(dex.closedFormSolves, 0); // the Puma's full pose: closed form
  EXPECT_EQ(dex.numericSolves, 0);
  for (const std::int64_t key : dex.cells)
    EXPECT_TRUE(std::binary_search(reach.cells.begin(), reach.cells.end(), key));
  EXPECT_LE(dex.volumeLower, dex.volume);
  EXPECT_LE(dex.volume, dex.volumeUpper);
  // Every cone orientation points the tool's z axis within the cone.
  for (const Eigen::Vector3d& rpy : d.orientations)
    EXPECT_LE(std::acos(-(rotationFromRpy(rpy) * Eigen::Vector3d::UnitZ()).z()), 0.5 + 1e-12);
}

TEST(Workspace, TheVolumeAloneEqualsTheFullAnalysisVolume) {
  // Forward kinematics alone gives the same cells as the analysis with the indices.
  Robot arm = loadPreset("thesis-a-angular-3dof.json");
  WorkspaceOptions o;
  o.samples = 50000;
  const WorkspaceResult full = analyzeWorkspace(arm, o);
  o.indices = false;
  const WorkspaceResult alone = analyzeWorkspace(arm, o);
  EXPECT_EQ(alone.cells, full.cells);
  EXPECT_EQ(alone.volume, full.volume);
  EXPECT_TRUE(std::isnan(alone.gciJoint.value));
  EXPECT_EQ(alone.quantities[0].defined, 0);
}

TEST(Workspace, SpatialElbowArmCoversTheSphericalShell) {
  Robot arm = loadPreset("thesis-a-angular-3dof.json");
  arm.joints[2].a = 2.0; // links of 3 m and 2 m: the shell 1 <= r <= 5
  WorkspaceOptions o;
  o.samples = 400000;
  o.resolution = 0.4;
  const WorkspaceResult r = analyzeWorkspace(arm, o);
  EXPECT_EQ(r.dimensions, 3);
  const double exact = 4.0 / 3.0 * pi * (125.0 - 1.0);
  EXPECT_LE(r.volumeLower, exact);
  EXPECT_GE(r.volumeUpper, exact);
  // The midpoint of [interior, occupied] cells is 6 % high at this coarse resolution (h is a
  // 25th of the diameter; the planar case at a 200th is within 2 %): the interval is the error.
  EXPECT_NEAR(r.volume, exact, 0.08 * exact);
  // The section through the centre is the annulus between the radii 1 and 5 (24 pi), within
  // the cells' resolution; a section at z = 4.8 is a small disc (radius 1.4: 2 pi).
  EXPECT_NEAR(workspaceSectionArea(r, 2, 0.01), 24 * pi, 0.15 * 24 * pi);
  EXPECT_LT(workspaceSectionArea(r, 2, 4.8), workspaceSectionArea(r, 2, 0.01) / 4);
}

TEST(Workspace, TheSameSeedGivesTheSameResultOnOneAndTwoThreads) {
  const Robot puma = loadPreset("puma560.json");
  WorkspaceOptions o;
  o.samples = 20000;
  o.rows = ComponentMask::fullPose();
  o.threads = 1;
  const WorkspaceResult a = analyzeWorkspace(puma, o);
  o.threads = 2;
  const WorkspaceResult b = analyzeWorkspace(puma, o);
  EXPECT_EQ(a.characteristicLength, b.characteristicLength);
  EXPECT_EQ(a.gciJoint.value, b.gciJoint.value);
  EXPECT_EQ(a.gciJoint.halfWidth, b.gciJoint.halfWidth);
  EXPECT_EQ(a.gciVolume.value, b.gciVolume.value);
  EXPECT_EQ(a.volume, b.volume);
  for (int k = 0; k < kWorkspaceQuantities; ++k) {
    EXPECT_EQ(a.quantities[static_cast<std::size_t>(k)].mean.value,
              b.quantities[static_cast<std::size_t>(k)].mean.value);
    EXPECT_EQ(a.quantities[static_cast<std::size_t>(k)].percentiles,
              b.quantities[static_cast<std::size_t>(k)].percentiles);
  }
  // A six-joint arm on the full pose: square, |det J| weighting; a characteristic length was
  // chosen.
  EXPECT_EQ(a.volumeWeighting, "|det J| (square task Jacobian)");
  EXPECT_GT(a.characteristicLength, 0.0);
  // Another seed gives another estimate, within the intervals (at the same L: the chosen L
  // comes from the seed's first samples).
  o.characteristicLength = a.characteristicLength;
  o.seed = 2;
  const WorkspaceResult c = analyzeWorkspace(puma, o);
  EXPECT_NE(c.gciJoint.value, a.gciJoint.value);
  EXPECT_NEAR(c.gciJoint.value, a.gciJoint.value, 3 * (a.gciJoint.halfWidth + c.gciJoint.halfWidth));
}

TEST(Workspace, ARegionKeepsOnlyItsSamples) {
  const double l1 = 1.0, l2 = 0.6;
  WorkspaceOptions o;
  o.rows = planeRows();
  o.samples = 200000;
  o.resolution = (l1 + l2) / 100;
  o.region = parseWorkspaceRegion("box:0,-2,-1,2,2,1"); // the half plane x >= 0
  const WorkspaceResult r = analyzeWorkspace(planar2R(l1, l2), o);
  EXPECT_NEAR(static_cast<double>(r.inRegion) / static_cast<double>(r.samples), 0.5, 0.01);
  EXPECT_NEAR(r.volume, 2 * pi * l1 * l2, 0.03 * 2 * pi * l1 * l2);
  EXPECT_GE(r.bounds.min().x(), 0.0);
  // By symmetry (q1 uniform) the GCI over the half is the GCI over the whole.
  WorkspaceOptions whole = o;
  whole.region.reset();
  const WorkspaceResult w = analyzeWorkspace(planar2R(l1, l2), whole);
  EXPECT_NEAR(r.gciJoint.value, w.gciJoint.value, 2 * (r.gciJoint.halfWidth + w.gciJoint.halfWidth));
}

TEST(Workspace, StopEndsTheAnalysisEarly) {
  const Robot puma = loadPreset("puma560.json");
  WorkspaceOptions o;
  o.samples = 2'000'000; // seconds of work
  o.threads = 2;
  StopPause control;
  long seen = 0;
  const WorkspaceResult r = analyzeWorkspace(
      puma, o,
      [&](long done, long total) {
        seen = done;
        EXPECT_EQ(total, 2'000'000);
        control.stop = true;
      },
      &control);
  EXPECT_FALSE(r.complete);
  EXPECT_GT(seen, 0);
  EXPECT_LT(r.samples, 200'000); // one progress step (1 %) plus the chunks in flight
  EXPECT_GT(r.samples, 0);
}

TEST(Workspace, SnapshotsGrowToTheSameFinalResultAndStopBetweenRounds) {
  const Robot puma = loadPreset("puma560.json");
  WorkspaceOptions o;
  o.samples = 8 * 1024 * 64; // 64 chunks per replica
  o.threads = 2;
  o.keepCloud = true;
  const WorkspaceResult plain = analyzeWorkspace(puma, o);
  std::vector<WorkspaceResult> seen;
  const WorkspaceResult r = analyzeWorkspace(puma, o, {}, nullptr,
                                             [&](const WorkspaceResult& s) { seen.push_back(s); });
  // The rounds end at 8, 16, 32, 64, 128, 192, ..., 448 of the 512 chunks: 10 snapshots before
  // the end.
  ASSERT_EQ(seen.size(), 10u);
  EXPECT_EQ(seen[0].samples, 8 * 1024);
  EXPECT_EQ(seen[4].samples, 128 * 1024);
  EXPECT_EQ(seen[5].samples, 192 * 1024);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_FALSE(seen[i].complete);
    EXPECT_EQ(seen[i].cloud.size(), seen[i].samples);
    // Every replica has samples from the first round on: the interval exists.
    EXPECT_TRUE(std::isfinite(seen[i].gciJoint.halfWidth)) << i;
    if (i > 0) {
      EXPECT_GT(seen[i].samples, seen[i - 1].samples);
    }
  }
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.samples, plain.samples);
  EXPECT_EQ(r.gciJoint.value, plain.gciJoint.value);
  EXPECT_EQ(r.gciJoint.halfWidth, plain.gciJoint.halfWidth);
  EXPECT_EQ(r.volume, plain.volume);
  EXPECT_EQ(r.quantities[3].percentiles, plain.quantities[3].percentiles);
  EXPECT_EQ(r.cloud.xyz, plain.cloud.xyz);
  // A snapshot holds the first samples of every replica: it equals an analysis of that many
  // samples (the resolution aside, which follows the number of samples).
  for (const std::size_t i : {std::size_t{0}, std::size_t{2}, std::size_t{6}}) {
    WorkspaceOptions fewer = o;
    fewer.samples = seen[i].samples;
    const WorkspaceResult f = analyzeWorkspace(puma, fewer);
    EXPECT_EQ(seen[i].gciJoint.value, f.gciJoint.value) << i;
    EXPECT_EQ(seen[i].gciJoint.halfWidth, f.gciJoint.halfWidth) << i;
    EXPECT_EQ(seen[i].quantities[1].mean.value, f.quantities[1].mean.value) << i;
    EXPECT_EQ(seen[i].quantities[1].percentiles, f.quantities[1].percentiles) << i;
  }

  // A stop set in a snapshot ends the analysis before the next round starts.
  StopPause control;
  long atStop = 0;
  const WorkspaceResult stopped = analyzeWorkspace(
      puma, o, {}, &control, [&](const WorkspaceResult& s) {
        if (s.samples >= 32 * 1024) {
          atStop = s.samples;
          control.stop = true;
        }
      });
  EXPECT_FALSE(stopped.complete);
  EXPECT_EQ(atStop, 32 * 1024);
  EXPECT_EQ(stopped.samples, atStop);
}

Task planarTask(const Eigen::Vector3d& point) {
  Task t;
  Waypoint w;
  w.position = point;
  w.constrained = planeRows();
  t.waypoints = {w};
  return t;
}

TEST(WorkspaceInDesign, TheDesignGciIsTheQuadraturesAndTheFitnessTermsAreExact) {
  const double l2 = 0.6;
  const double exact =
      simpson([&](double q) { return inverseCn2R(1.0, l2, q); }, 0, pi, 20000) / pi;
  const Task task = planarTask({0.5, 0.5, 0.0});
  const double g = designGci(planar2R(1.0, l2), task, 16384, 0.0);
  EXPECT_NEAR(g, exact, 2e-3 * exact);
  // The task's region counts: a sphere beyond the arm's reach leaves no sample, no GCI.
  Task far = task;
  WorkspaceRegion away;
  away.shape = WorkspaceRegion::Shape::Sphere;
  away.centre = {10, 0, 0};
  away.radius = 1;
  far.region = away;
  EXPECT_TRUE(std::isnan(designGci(planar2R(1.0, l2), far, 1024, 0.0)));

  // The weighted fitness adds w (-log GCI); NSGA-II gets -log GCI as its last objective.
  DesignEvaluation e;
  e.qep = 0.0;
  e.indices.fill(std::numeric_limits<double>::quiet_NaN());
  e.gci = 0.5;
  FitnessSettings s;
  s.useIndex.fill(false);
  s.useIndex[1] = true; // KM, undefined here: +50
  s.gci.use = true;
  s.gci.weight = 2.0;
  s.fitness = FitnessForm::Weighted;
  EXPECT_DOUBLE_EQ(weightedFitness(e, task, s), 50.0 + 2.0 * std::log(2.0));
  const std::vector<double> f = paretoObjectives(e, s);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_DOUBLE_EQ(f[2], std::log(2.0));
  s.gci.use = false;
  EXPECT_DOUBLE_EQ(weightedFitness(e, task, s), 50.0);
  EXPECT_EQ(paretoObjectives(e, s).size(), 2u);
}

TEST(WorkspaceInDesign, ARunOnTheGciAloneEndsNearTheQuadraturesBestLength) {
  // G(r) on a grid: its maximum.
  double bestR = 0.0, bestG = -1.0;
  for (double r = 0.3; r <= 1.5 + 1e-9; r += 0.01) {
    const double g = simpson([&](double q) { return inverseCn2R(1.0, r, q); }, 0, pi, 2000) / pi;
    if (g > bestG) bestG = g, bestR = r;
  }
  ASSERT_GT(bestR, 0.35);
  ASSERT_LT(bestR, 1.45); // inside the bounds: a true maximum
  DesignJob job;
  job.templ = planar2R(1.0, 1.0);
  job.task = planarTask({0.5, 0.5, 0.0});
  job.threads = 2;
  job.settings.templateRobot = job.templ.name;
  job.settings.fitness = FitnessForm::Weighted;
  job.settings.useIndex.fill(false);
  job.settings.gci.use = true;
  job.settings.gci.samples = 2048;
  job.settings.population = 16;
  job.settings.generations = 20;
  job.settings.seed = 4;
  job.settings.parameters = {DesignParameter{1, DesignQuantity::A, 0.3, 1.5}};
  DesignService service(job);
  const DesignRun run = service.run();
  ASSERT_EQ(run.bestDesign.size(), 1);
  EXPECT_NEAR(run.bestDesign(0), bestR, 0.05);
  ASSERT_TRUE(run.best.gci);
  EXPECT_NEAR(*run.best.gci, bestG, 0.01 * bestG);
  EXPECT_EQ(run.best.reached, 1);

  // The settings and the best design's GCI survive the project file.
  const DesignRun back = designRunFromJson(designRunToJson(run));
  EXPECT_TRUE(back.settings.gci.use);
  EXPECT_EQ(back.settings.gci.samples, 2048);
  EXPECT_EQ(back.best.gci, run.best.gci);

  // With the thesis' fitness on EvoNorm there is no GCI term: refused with its path.
  job.settings.fitness = FitnessForm::Thesis;
  const std::vector<Problem> problems = validate(job.settings);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].path, "gci");
  EXPECT_EQ(problems[0].code, ProblemCode::GciNeedsWeighted);
  job.settings.algorithm = Algorithm::Nsga2; // NSGA-II uses objectives, not the fitness form
  EXPECT_TRUE(validate(job.settings).empty());
  job.settings.gci.samples = 10;
  EXPECT_EQ(validate(job.settings).at(0).path, "gci.samples");
}

TEST(Workspace, BadInputIsRefusedWithTheReason) {
  Robot slider = planar2R(1.0, 1.0);
  slider.joints[1].type = JointType::Prismatic;
  WorkspaceOptions o;
  o.samples = 1000;
  try {
    analyzeWorkspace(slider, o);
    ADD_FAILURE() << "a stroke without limits was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("prismatic without limits"), std::string::npos);
  }
  o.replicas = 1;
  EXPECT_THROW(analyzeWorkspace(planar2R(1, 1), o), std::invalid_argument);
  o.replicas = 8;
  o.samples = 4;
  EXPECT_THROW(analyzeWorkspace(planar2R(1, 1), o), std::invalid_argument);

  for (const char* bad : {"cube:1,2,3", "box:1,2,3", "box:0,0,0,1,1,x", "box:1,0,0,0,1,1",
                          "sphere:0,0,0,-1", "task"})
    EXPECT_THROW(parseWorkspaceRegion(bad), std::invalid_argument) << bad;
  const WorkspaceRegion s = parseWorkspaceRegion("sphere:1,2,3,0.5");
  EXPECT_TRUE(s.contains(Eigen::Vector3d(1.2, 2, 3)));
  EXPECT_FALSE(s.contains(Eigen::Vector3d(1.6, 2, 3)));
  Task t;
  Waypoint a, b;
  a.position = {0, 0, 0};
  b.position = {1, 0, 0};
  t.waypoints = {a, b};
  const WorkspaceRegion around = parseWorkspaceRegion("task:0.2", &t);
  EXPECT_TRUE(around.contains(Eigen::Vector3d(1.1, 0.1, -0.1)));
  EXPECT_FALSE(around.contains(Eigen::Vector3d(1.3, 0, 0)));
}

} // namespace
} // namespace ms::test
