#pragma once
// The plant model (general-sys):  x' = A x + B u + D v,  y = C x,
// x in R^n (state), u in R^q (known input), v in R^m (unknown input), y in R^p (output).
// Time is in seconds; units of x, u, v, y are the user's, stated once in plant.yaml.
#include <Eigen/Dense>
#include <string>

namespace reset_uio {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

struct LinearSystem {
  Matrix A, B, C, D;

  int n() const { return static_cast<int>(A.rows()); }
  int q() const { return static_cast<int>(B.cols()); }
  int m() const { return static_cast<int>(D.cols()); }
  int p() const { return static_cast<int>(C.rows()); }

  // Shapes agree (A n×n, B n×q, C p×n, D n×m, n ≥ 1) and all entries finite.
  // Throws Error(kSize / kNonFinite) naming the matrix.
  void validate() const;
};

// Shape and finiteness checks shared by every loader and constructor.
void requireShape(const Matrix& M, long rows, long cols, const std::string& name);
void requireFinite(const Matrix& M, const std::string& name);
void requireFinite(const Vector& v, const std::string& name);

// Numerical rank with the SVD and the usual tolerance max(r,c)·eps·σ_max.
int numericalRank(const Matrix& M);

// Largest real part of the eigenvalues; Hurwitz ⇔ < 0.
double spectralAbscissa(const Matrix& M);
bool isHurwitz(const Matrix& M);

// Largest modulus of the eigenvalues; Schur (discrete-time stable) ⇔ < 1.
double spectralRadius(const Matrix& M);
bool isSchur(const Matrix& M);

// PBH test: (C, A) detectable ⇔ rank([λI - A; C]) = n for every eigenvalue λ, Re λ ≥ 0.
bool isDetectable(const Matrix& A, const Matrix& C);

// Discrete PBH test: (C, A) detectable ⇔ rank([λI - A; C]) = n for every eigenvalue λ
// with |λ| ≥ 1 (the modes of x_{k+1} = A x_k that do not decay).
bool isDetectableDiscrete(const Matrix& A, const Matrix& C);

}  // namespace reset_uio
