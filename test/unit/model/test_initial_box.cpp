// InitialBox (Assumption 1): its corners against an enumeration built another way, the
// corner count without the corners, and the bad boxes, each refused naming its field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/model/initial_box.h"

namespace reset_uio {
namespace {

// The corners by doubling: start from `lower`; each free axis in turn (lowest index first)
// appends a copy of the corners so far with that axis at `upper`.
Matrix cornersByDoubling(const Vector& lower, const Vector& upper) {
  Matrix corners = lower;
  for (long i = 0; i < lower.size(); ++i) {
    if (!(lower(i) < upper(i))) continue;
    Matrix raised = corners;
    raised.row(i).setConstant(upper(i));
    Matrix both(corners.rows(), 2 * corners.cols());
    both << corners, raised;
    corners = both;
  }
  return corners;
}

// The field named by the Error that `f` throws, with its kind; "" if it throws none.
template <typename F>
std::string fieldOf(F&& f, ErrorKind expected_kind) {
  try {
    f();
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), expected_kind) << err.what();
    return err.field();
  }
  return "";
}

TEST(InitialBox, CornersMatchTheDoublingEnumerationBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  std::bernoulli_distribution pinned(0.3);
  for (int trial = 0; trial < 50; ++trial) {
    const long n = 1 + trial % 9;
    InitialBox box{Vector(n), Vector(n)};
    for (long i = 0; i < n; ++i) {
      box.lower(i) = value(rng);
      box.upper(i) = pinned(rng) ? box.lower(i) : box.lower(i) + 1.0 + std::abs(value(rng));
    }
    const Matrix expected = cornersByDoubling(box.lower, box.upper);
    const Matrix corners = box.vertices();
    ASSERT_EQ(corners.rows(), n);
    ASSERT_EQ(corners.cols(), expected.cols()) << "trial " << trial;
    EXPECT_EQ(box.vertexCount(), expected.cols());
    EXPECT_TRUE((corners.array() == expected.array()).all()) << "trial " << trial;
  }
}

TEST(InitialBox, PaperBoxHasTwoCornersAndTheirErrors) {
  // x(0) = (-5, x2, 10), x2 ∈ [-5, 5]: the first corner at lower, the second raises x2.
  const InitialBox box{(Vector(3) << -5, -5, 10).finished(), (Vector(3) << -5, 5, 10).finished()};
  EXPECT_EQ(box.vertexCount(), 2);
  const Matrix corners = box.vertices();
  EXPECT_TRUE(corners.col(0).isApprox((Vector(3) << -5, -5, 10).finished()));
  EXPECT_TRUE(corners.col(1).isApprox((Vector(3) << -5, 5, 10).finished()));
  const Vector x_hat0 = (Vector(3) << 1, 2, 3).finished();
  const Matrix errors = box.vertexErrors(x_hat0);  // e_vi(0) = x̂(0) - v_i
  EXPECT_TRUE((errors.array() == ((-corners).colwise() + x_hat0).array()).all());
  EXPECT_TRUE((initialVertexErrors(x_hat0, box.lower, box.upper).array() == errors.array()).all());
  // A fully pinned box is one corner, the point itself.
  EXPECT_EQ((InitialBox{box.lower, box.lower}.vertexCount()), 1);
}

TEST(InitialBox, CountsTwentyFreeAxesWithoutBuildingThem) {
  // 2^20 corners of 25 entries would be 200 MB; the count reads only the bounds.
  InitialBox box{Vector::Zero(25), Vector::Ones(25)};
  box.upper.tail(5).setZero();  // 5 pinned axes
  EXPECT_EQ(box.vertexCount(), 1L << 20);
}

TEST(InitialBox, BadBoxesNameTheirField) {
  const Vector zero = Vector::Zero(3), one = Vector::Ones(3);
  EXPECT_EQ(fieldOf([&] { (InitialBox{zero, Vector::Ones(2)}).vertices(); }, ErrorKind::kSize),
            "initial_state_box/upper");
  EXPECT_EQ(fieldOf([&] { (InitialBox{zero, one}).validate(4); }, ErrorKind::kSize),
            "initial_state_box/lower");
  EXPECT_EQ(fieldOf([&] { (InitialBox{Vector(), Vector()}).vertexCount(); }, ErrorKind::kSize),
            "initial_state_box/lower");
  Vector nan_upper = one;
  nan_upper(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fieldOf([&] { (InitialBox{zero, nan_upper}).vertexCount(); }, ErrorKind::kNonFinite),
            "initial_state_box/upper");
  EXPECT_EQ(fieldOf([&] { (InitialBox{zero, nan_upper}).validate(3, "monte_carlo/initial_state_box"); },
                    ErrorKind::kNonFinite),
            "monte_carlo/initial_state_box/upper");
  Vector low_upper = one;
  low_upper(1) = -1.0;
  try {
    InitialBox{zero, low_upper}.validate(3);
    FAIL() << "lower > upper must be refused";
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kConfig);
    EXPECT_EQ(err.field(), "initial_state_box/lower");
    EXPECT_NE(std::string(err.what()).find("entry 2 "), std::string::npos) << err.what();  // from 1
  }
  EXPECT_EQ(fieldOf([&] { (InitialBox{zero, low_upper}).vertices(); }, ErrorKind::kConfig),
            "initial_state_box/lower");
  EXPECT_EQ(fieldOf([&] { (InitialBox{zero, one}).vertexErrors(Vector::Zero(2)); }, ErrorKind::kSize),
            "x_hat0");
}

TEST(InitialBox, MoreThanTwentyFreeAxesHaveNoCorners) {
  const InitialBox box{Vector::Zero(21), Vector::Ones(21)};
  EXPECT_NO_THROW(box.validate(21));  // a valid box (the uniform W₀ needs no corners)
  EXPECT_EQ(fieldOf([&] { box.vertexCount(); }, ErrorKind::kConfig), "initial_state_box");
  EXPECT_EQ(fieldOf([&] { box.vertices("uio/gain/initial_state_box"); }, ErrorKind::kConfig),
            "uio/gain/initial_state_box");
}

}  // namespace
}  // namespace reset_uio
