#include "eeg_synth/subject_profile.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

namespace bcisim::eeg {
namespace {

TEST(SubjectProfile, DrawIsDeterministicBoundedAndDiffersBetweenSubjects) {
  const PopulationParams pop;
  const auto a = draw_subject(pop, 7, 3), b = draw_subject(pop, 7, 3), c = draw_subject(pop, 7, 4),
             d = draw_subject(pop, 8, 3);
  const auto ra = describe(a), rb = describe(b), rc = describe(c), rd = describe(d);
  ASSERT_EQ(ra.size(), rb.size());
  int differ_c = 0, differ_d = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].value, rb[i].value) << ra[i].name;
    differ_c += ra[i].value != rc[i].value ? 1 : 0;
    differ_d += ra[i].value != rd[i].value ? 1 : 0;
  }
  EXPECT_GT(differ_c, 40);
  EXPECT_GT(differ_d, 40);
  // Every drawn parameter stays in its population range (task parameters may be scaled down by
  // the inefficiency, never up).
  const auto rows = describe(pop);
  for (const auto& s : default_subjects(50)) {
    const auto r = describe(s);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_LE(r[i + 2].value, rows[i].distribution.hi) << rows[i].name;
      EXPECT_GE(r[i + 2].value, rows[i].distribution.lo * (1.0 - s.bci_inefficiency)) << rows[i].name;
    }
  }
}

TEST(SubjectProfile, InefficiencyScalesTheTaskModulation) {
  PopulationParams pop;
  pop.bci_inefficiency = {0.5, 0.0, 0.5, 0.5};
  pop.erd_mu_depth = {0.6, 0.0, 0.6, 0.6};
  pop.ssvep_amplitude_uv = {4.0, 0.0, 4.0, 4.0};
  const auto s = draw_subject(pop, 1, 0);
  EXPECT_DOUBLE_EQ(s.erd_mu_depth, 0.3);
  EXPECT_DOUBLE_EQ(s.ssvep_amplitude_uv, 3.0);
}

TEST(SubjectProfile, TenDefaultSubjectsAndPrintableRows) {
  const auto subjects = default_subjects();
  ASSERT_EQ(subjects.size(), kDefaultSubjectCount);
  std::set<double> p300;
  for (const auto& s : subjects) p300.insert(s.p300_latency_s);
  EXPECT_EQ(p300.size(), subjects.size());
  const auto rows = describe(subjects[0]);
  EXPECT_EQ(rows[0].name, "population_seed");
  EXPECT_EQ(rows[1].name, "subject_index");
  bool found = false;
  for (const auto& r : rows)
    if (r.name == "p300_latency_s") {
      found = true;
      EXPECT_EQ(r.unit, "s");
      EXPECT_FALSE(r.description.empty());
    }
  EXPECT_TRUE(found);
  std::printf("default subjects (index: P300 latency ms, ERD mu %%, SSVEP uV, inefficiency):");
  for (const auto& s : subjects)
    std::printf(" %llu: %.0f/%.0f/%.1f/%.2f;", static_cast<unsigned long long>(s.subject_index), s.p300_latency_s * 1e3,
                s.erd_mu_depth * 100, s.ssvep_amplitude_uv, s.bci_inefficiency);
  std::printf("\n");
}

}  // namespace
}  // namespace bcisim::eeg
