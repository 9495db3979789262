// The shared rules of a restart's contact history (touchdown/dem_setup/contact_history_rules.hpp),
// which the CPU reference and the CUDA backend both call: each rule refuses its case with the
// full expected message (byte for byte: the messages the backends gave before the move), in the
// documented order, and a well-formed history passes. The lists' answers are given by a stand-in,
// so every refusal is reached for either backend, including those a real bed reaches only
// through a hand-edited file.
#include "touchdown/dem_setup/contact_history_rules.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

#include "touchdown/errors.hpp"

namespace touchdown {
namespace {

/// A backend's lists as sets: the neighbour pairs, the touching pairs, the listed plane contacts
/// and those whose spring the set-up evaluation cleared.
struct StandInLists final : dem_setup::ContactHistoryLists {
  std::set<std::pair<std::int64_t, std::int64_t>> neighbours, touching;
  std::set<std::pair<std::int64_t, std::int32_t>> near_planes, cleared;
  bool are_neighbours(std::int64_t i, std::int64_t j) const override {
    return neighbours.count({i, j}) != 0;
  }
  bool touch(std::int64_t i, std::int64_t j) const override { return touching.count({i, j}) != 0; }
  bool is_near_plane(std::int64_t particle, std::int32_t plane) const override {
    return near_planes.count({particle, plane}) != 0;
  }
  bool plane_spring_cleared(std::int64_t particle, std::int32_t plane) const override {
    return cleared.count({particle, plane}) != 0;
  }
};

/// Three particles; pair (0, 1) neighbours and touches, (0, 2) neighbours only; particle 1 is near
/// planes[0] "floor" and touches it, particle 2 is near it but the set-up cleared its spring.
struct Fixture {
  std::vector<Plane> planes;
  StandInLists lists;
  ContactHistory history;
  Fixture() {
    Plane floor;
    floor.name = "floor";
    planes.push_back(floor);
    lists.neighbours = {{0, 1}, {0, 2}};
    lists.touching = {{0, 1}};
    lists.near_planes = {{1, 0}, {2, 0}};
    lists.cleared = {{2, 0}};
    history.pairs.push_back({0, 1, Vec3{1e-6, 0.0, 0.0}, Vec3{}});
    history.walls.push_back({1, 0, Vec3{0.0, 2e-6, 0.0}, Vec3{}});
    history.force.assign(3, Vec3{0.0, 0.0, -1.0});
    history.torque.assign(3, Vec3{});
    history.source = "run.h5, frame 4";
  }
  /// The message of the refusal (after the set-up evaluation unless told), or "" when accepted.
  std::string refusal(bool after_setup = true, bool rolling = false) const {
    try {
      dem_setup::check_contact_history(history, 3, planes, rolling, after_setup, lists);
    } catch (const InvalidSceneError& e) {
      return e.what();
    }
    return {};
  }
};

TEST(ContactHistoryRules, WellFormedHistoryPassesBothPasses) {
  const Fixture f;
  EXPECT_EQ(f.refusal(false), "");
  EXPECT_EQ(f.refusal(true), "");
  Fixture no_source;
  no_source.history.source.clear();
  EXPECT_EQ(no_source.refusal(), "");
}

TEST(ContactHistoryRules, PairOutOfOrderOrRangeIsRefused) {
  Fixture f;
  f.history.pairs[0].particle_i = 1;
  f.history.pairs[0].particle_j = 0;
  EXPECT_EQ(f.refusal(false),
            "contact_history.pairs[0] (from run.h5, frame 4) = (1, 0) is not a pair i < j of the "
            "3 particles");
  f.history.pairs[0] = {0, 3, Vec3{}, Vec3{}};
  f.history.source.clear();
  EXPECT_EQ(f.refusal(false),
            "contact_history.pairs[0] = (0, 3) is not a pair i < j of the 3 "
            "particles");
}

TEST(ContactHistoryRules, RollingTorqueWithoutTheElasticPlasticLawIsRefused) {
  Fixture f;
  f.history.pairs[0].rolling_torque = Vec3{0.0, 0.5, 0.0};
  EXPECT_EQ(f.refusal(false),
            "contact_history.pairs[0] (from run.h5, frame 4).rolling_torque = (0, 0.5, 0) is not "
            "zero, but no pair of this scene uses rolling_model elastic_plastic (the run that "
            "wrote it did)");
  EXPECT_EQ(f.refusal(true, true), "");  // the law on: kept
  Fixture w;
  w.history.walls[0].rolling_torque = Vec3{0.25, 0.0, 0.0};
  EXPECT_EQ(w.refusal(false),
            "contact_history.walls[0] (from run.h5, frame 4).rolling_torque = (0.25, 0, 0) is not "
            "zero, but no pair of this scene uses rolling_model elastic_plastic (the run that "
            "wrote it did)");
}

TEST(ContactHistoryRules, PairThatIsNotNeighboursIsRefused) {
  Fixture f;
  f.history.pairs.push_back({1, 2, Vec3{}, Vec3{}});
  EXPECT_EQ(f.refusal(false),
            "contact_history.pairs[1] (from run.h5, frame 4) = (1, 2): the particles are not "
            "neighbours here (farther apart than the skin), so they cannot be in contact; the "
            "history does not belong to these particles");
}

TEST(ContactHistoryRules, NeighboursThatDoNotTouchAreRefusedOnlyAfterTheSetUpEvaluation) {
  Fixture f;
  f.history.pairs.push_back({0, 2, Vec3{0.0, 0.0, 1e-7}, Vec3{}});
  EXPECT_EQ(f.refusal(false), "");  // before it the touch is not known yet
  EXPECT_EQ(f.refusal(true),
            "contact_history.pairs[1] (from run.h5, frame 4) = (0, 2): the particles do not "
            "touch here, so the history does not belong to these particles");
}

TEST(ContactHistoryRules, PlaneContactWithParticleOrPlaneOutOfRangeIsRefused) {
  Fixture f;
  f.history.walls[0].particle = -1;
  EXPECT_EQ(f.refusal(false),
            "contact_history.walls[0] (from run.h5, frame 4): particle -1 is "
            "not one of the 3 particles");
  Fixture p;
  p.history.walls[0].plane = 1;
  EXPECT_EQ(p.refusal(false),
            "contact_history.walls[0] (from run.h5, frame 4): planes[1] does "
            "not exist (the scene has 1 planes)");
}

TEST(ContactHistoryRules, PlaneContactNotNearThePlaneIsRefused) {
  Fixture f;
  f.history.walls[0].particle = 0;
  EXPECT_EQ(f.refusal(false),
            "contact_history.walls[0] (from run.h5, frame 4): particle 0 is not near planes[0] "
            "(\"floor\") here, so it cannot touch it; the history does not belong to this scene");
}

TEST(ContactHistoryRules, PlaneSpringWhereTheSetUpClearedItIsRefusedAfterTheSetUpEvaluation) {
  Fixture f;
  f.history.walls.push_back({2, 0, Vec3{3e-6, 0.0, 0.0}, Vec3{}});
  EXPECT_EQ(f.refusal(false), "");
  EXPECT_EQ(f.refusal(true),
            "contact_history.walls[1] (from run.h5, frame 4): particle 2 does not touch planes[0] "
            "(\"floor\") here, so the history does not belong to this scene");
  // A zero spring (a rolling torque only) carries nothing the cleared contact contradicts.
  f.history.walls[1].tangential_displacement = Vec3{};
  f.history.walls[1].rolling_torque = Vec3{0.0, 0.0, 1e-3};
  EXPECT_EQ(f.refusal(true, true), "");
}

TEST(ContactHistoryRules, ForcesOutsideTheParticlesOrTorqueCountMismatchAreRefused) {
  Fixture f;
  f.history.force_first = 1;
  EXPECT_EQ(f.refusal(false),
            "contact_history (from run.h5, frame 4): forces of particles 1 .. 3 "
            "(3 torques) for a scene of 3 particles");
  Fixture t;
  t.history.torque.pop_back();
  EXPECT_EQ(t.refusal(false),
            "contact_history (from run.h5, frame 4): forces of particles 0 .. 2 "
            "(2 torques) for a scene of 3 particles");
  Fixture fewer;  // a restart's scene with added particles: the first ones' loads only
  fewer.history.force.pop_back();
  fewer.history.torque.pop_back();
  EXPECT_EQ(fewer.refusal(), "");
}

TEST(ContactHistoryRules, PairsAreCheckedBeforePlaneContactsAndForces) {
  Fixture f;
  f.history.pairs[0].particle_j = 7;
  f.history.walls[0].plane = 9;
  f.history.force_first = -1;
  EXPECT_EQ(f.refusal(false).rfind("contact_history.pairs[0]", 0), 0u);
  f.history.pairs[0].particle_j = 1;
  EXPECT_EQ(f.refusal(false).rfind("contact_history.walls[0]", 0), 0u);
  f.history.walls[0].plane = 0;
  EXPECT_EQ(f.refusal(false).rfind("contact_history (from", 0), 0u);
}

TEST(ContactHistoryRules, ClumpMembersKeepTheSetUpLoads) {
  EXPECT_TRUE(dem_setup::takes_restored_loads({}, 2));
  const std::vector<std::int32_t> clump_of{-1, 0, 0};
  EXPECT_TRUE(dem_setup::takes_restored_loads(clump_of, 0));
  EXPECT_FALSE(dem_setup::takes_restored_loads(clump_of, 1));
  EXPECT_FALSE(dem_setup::takes_restored_loads(clump_of, 2));
}

}  // namespace
}  // namespace touchdown
