// CSDP behind solveSdp (sdp.h): the problem as CSDP's dual, A_i = F_i, C = -F0, with our
// parameters instead of param.csdp, and storage that is released whatever happens.
#include <cstdlib>

#include "reset_uio/core/common/errors.h"
#include "core/numerics/sdp_backend.h"

extern "C" {
#include <declarations.h>
}

namespace reset_uio::sdp_detail {
namespace {

template <typename T>
T* cmalloc(size_t count) {
  void* p = std::malloc(sizeof(T) * (count == 0 ? 1 : count));
  if (!p) throw Error(ErrorKind::kSolver, "sdp", "out of memory allocating CSDP storage");
  return static_cast<T*>(p);
}

// Frees a CSDP constraint's linked list of sparse blocks (allocated with cmalloc).
void freeBlockChain(sparseblock* p) {
  while (p) {
    sparseblock* next = p->next;
    std::free(p->entries);
    std::free(p->iindices);
    std::free(p->jindices);
    std::free(p);
    p = next;
  }
}

// CSDP's storage for one problem; released in the destructor whatever happens.
struct CsdpProblem {
  int n = 0, k = 0;
  blockmatrix C{0, nullptr};
  double* a = nullptr;
  constraintmatrix* constraints = nullptr;
  blockmatrix X{0, nullptr}, Z{0, nullptr};
  double* y = nullptr;
  bool have_solution = false;

  ~CsdpProblem() {
    if (have_solution) {
      free_prob(n, k, C, a, constraints, X, y, Z);  // frees C, a, constraints, X, y, Z
      return;
    }
    if (constraints) {
      for (int i = 1; i <= k; ++i) {
        freeBlockChain(constraints[i].blocks);
      }
      std::free(constraints);
    }
    if (C.blocks) {
      for (int b = 1; b <= C.nblocks; ++b) std::free(C.blocks[b].data.mat);
      std::free(C.blocks);
    }
    std::free(a);
  }
};

// The working storage easy_sdp() would allocate, with our parameters instead of
// initparams() (which reads param.csdp from the cwd and prints).
int runCsdp(CsdpProblem& prob, const SdpOptions& o, double* pobj, double* dobj) {
  const int n = prob.n, k = prob.k;
  paramstruc params;
  params.axtol = o.axtol;
  params.atytol = o.atytol;
  params.objtol = o.objtol;
  params.pinftol = o.pinftol;
  params.dinftol = o.dinftol;
  params.maxiter = o.maxiter;
  params.minstepfrac = o.minstepfrac;
  params.maxstepfrac = o.maxstepfrac;
  params.minstepp = o.minstepp;
  params.minstepd = o.minstepd;
  params.usexzgap = o.usexzgap;
  params.tweakgap = o.tweakgap;
  params.affine = o.affine;
  params.perturbobj = o.perturbobj;
  params.fastmode = o.fastmode;
  const int printlevel = o.printlevel;

  blockmatrix work1, work2, work3, bestx, bestz, cholxinv, cholzinv, Zi, dZ, dX;
  alloc_mat(prob.C, &work1);
  alloc_mat(prob.C, &work2);
  alloc_mat(prob.C, &work3);
  alloc_mat_packed(prob.C, &bestx);
  alloc_mat_packed(prob.C, &bestz);
  alloc_mat_packed(prob.C, &cholxinv);
  alloc_mat_packed(prob.C, &cholzinv);
  alloc_mat(prob.C, &Zi);
  alloc_mat(prob.C, &dZ);
  alloc_mat(prob.C, &dX);
  const size_t nk = static_cast<size_t>(std::max(n, k)) + 1;
  std::vector<double*> vecs;
  auto vec = [&](size_t count) { vecs.push_back(cmalloc<double>(count)); return vecs.back(); };
  double* besty = vec(k + 1);
  double* wv[8];
  for (double*& w : wv) w = vec(nk);
  double* diagO = vec(nk);
  double* rhs = vec(k + 1);
  double* dy = vec(k + 1);
  double* dy1 = vec(k + 1);
  double* Fp = vec(k + 1);
  const int ldam = (k % 2 == 0) ? k + 1 : k;
  double* O = vec(static_cast<size_t>(ldam) * ldam);

  // issparse and the by-block cross links, as easy_sdp() sets them.
  for (int i = 1; i <= k; ++i)
    for (sparseblock* p = prob.constraints[i].blocks; p; p = p->next) {
      const double kk = k, ne = p->numentries, bs = p->blocksize;
      p->issparse = (kk * kk * ne * ne > 0.125 * kk * bs * bs * bs && p->numentries > 5) ? 0 : 1;
      if (prob.C.blocks[p->blocknum].blockcategory == DIAG) p->issparse = 1;
      p->nextbyblock = nullptr;
    }
  for (int i = 1; i <= k; ++i)
    for (sparseblock* p = prob.constraints[i].blocks; p; p = p->next) {
      if (p->nextbyblock) continue;
      sparseblock* prev = nullptr;
      for (int j = i + 1; j <= k; ++j)
        for (sparseblock* q = prob.constraints[j].blocks; q; q = q->next)
          if (q->blocknum == p->blocknum) {
            (prev ? prev : p)->nextbyblock = q;
            q->nextbyblock = nullptr;
            prev = q;
            break;
          }
    }
  std::vector<sparseblock*> byblocks(prob.C.nblocks + 1, nullptr);
  for (int i = 1; i <= k; ++i)
    for (sparseblock* p = prob.constraints[i].blocks; p; p = p->next)
      if (!byblocks[p->blocknum]) byblocks[p->blocknum] = p;

  constraintmatrix fill{nullptr};
  makefill(k, prob.C, prob.constraints, &fill, work1, printlevel);
  sort_entries(k, prob.C, prob.constraints);

  const int ret = sdp(n, k, prob.C, prob.a, 0.0, prob.constraints, byblocks.data(), fill, prob.X,
                      prob.y, prob.Z, cholxinv, cholzinv, pobj, dobj, work1, work2, work3, wv[0],
                      wv[1], wv[2], wv[3], wv[4], wv[5], wv[6], wv[7], diagO, bestx, besty, bestz,
                      Zi, O, rhs, dZ, dX, dy, dy1, Fp, printlevel, params);

  free_mat(work1);
  free_mat(work2);
  free_mat(work3);
  free_mat_packed(bestx);
  free_mat_packed(bestz);
  free_mat_packed(cholxinv);
  free_mat_packed(cholzinv);
  free_mat(Zi);
  free_mat(dZ);
  free_mat(dX);
  for (double* v : vecs) std::free(v);
  freeBlockChain(fill.blocks);
  return ret;
}

}  // namespace

SdpResult solveWithCsdp(const SdpProblem& problem, const std::vector<long>& active, const SdpOptions& options) {
  SdpResult result;
  result.y = Vector::Zero(problem.cost.size());
  CsdpProblem prob;
  prob.k = static_cast<int>(active.size());
  const int nblocks = static_cast<int>(problem.blocks.size());
  prob.C.nblocks = nblocks;
  prob.C.blocks = cmalloc<blockrec>(nblocks + 1);
  for (int b = 1; b <= nblocks; ++b) prob.C.blocks[b].data.mat = nullptr;
  for (int b = 1; b <= nblocks; ++b) {
    const Matrix& F0 = problem.blocks[b - 1].F0;
    const int size = static_cast<int>(F0.rows());
    prob.n += size;
    blockrec& rec = prob.C.blocks[b];
    rec.blockcategory = MATRIX;
    rec.blocksize = size;
    rec.data.mat = cmalloc<double>(static_cast<size_t>(size) * size);
    for (int i = 1; i <= size; ++i)
      for (int j = 1; j <= size; ++j) {
        const int lo = std::min(i, j), hi = std::max(i, j);  // upper triangle: exactly symmetric
        rec.data.mat[ijtok(i, j, size)] = -F0(lo - 1, hi - 1);  // C = -F0
      }
  }
  prob.a = cmalloc<double>(prob.k + 1);
  prob.constraints = cmalloc<constraintmatrix>(prob.k + 1);
  for (int i = 0; i <= prob.k; ++i) prob.constraints[i].blocks = nullptr;
  for (int c = 1; c <= prob.k; ++c) {
    const long var = active[c - 1];
    prob.a[c] = problem.cost(var);
    sparseblock** tail = &prob.constraints[c].blocks;
    for (int b = 1; b <= nblocks; ++b) {
      const Matrix& Fi = problem.blocks[b - 1].F[var];
      const int size = static_cast<int>(Fi.rows());
      int nnz = 0;
      for (int j = 0; j < size; ++j)
        for (int i = 0; i <= j; ++i) nnz += Fi(i, j) != 0.0;
      if (nnz == 0) continue;
      sparseblock* blk = cmalloc<sparseblock>(1);
      blk->next = nullptr;
      blk->nextbyblock = nullptr;
      blk->entries = nullptr;
      blk->iindices = nullptr;
      blk->jindices = nullptr;
      *tail = blk;  // linked before filling: freed by ~CsdpProblem if an allocation throws
      tail = &blk->next;
      blk->entries = cmalloc<double>(nnz + 1);
      blk->iindices = cmalloc<int>(nnz + 1);
      blk->jindices = cmalloc<int>(nnz + 1);
      blk->numentries = nnz;
      blk->blocknum = b;
      blk->blocksize = size;
      blk->constraintnum = c;
      blk->issparse = 1;
      int e = 1;
      for (int j = 0; j < size; ++j)
        for (int i = 0; i <= j; ++i)
          if (Fi(i, j) != 0.0) {
            blk->iindices[e] = i + 1;  // CSDP: 1-based, upper triangle (i ≤ j)
            blk->jindices[e] = j + 1;
            blk->entries[e] = Fi(i, j);
            ++e;
          }
    }
  }

  initsoln(prob.n, prob.k, prob.C, prob.a, prob.constraints, &prob.X, &prob.y, &prob.Z);
  prob.have_solution = true;
  double pobj = 0.0, dobj = 0.0;
  const int ret = runCsdp(prob, options, &pobj, &dobj);
  result.solver_code = ret;
  result.primal_objective = pobj;
  result.dual_objective = dobj;
  switch (ret) {
    case 0: result.status = SdpStatus::kSolved; break;
    case 1: result.status = SdpStatus::kUnbounded; break;
    case 2: result.status = SdpStatus::kInfeasible; break;
    case 3: result.status = SdpStatus::kReducedAccuracy; break;
    default: result.status = SdpStatus::kFailed; break;
  }
  if (result.usable()) {
    for (int c = 1; c <= prob.k; ++c) result.y(active[c - 1]) = prob.y[c];
  }
  return result;
}

}  // namespace reset_uio::sdp_detail
