// wsan/multi/glpk_allocation.hpp — the ILP of Eq. 3.5–3.7 solved exactly with GLPK (link GLPK::GLPK;
// the rest of wsan does not need GLPK). See wsan/multi/task_allocation.hpp for the model and its decisions.
#pragma once

#include <glpk.h>

#include <cmath>      // std::lround
#include <memory>     // std::unique_ptr
#include <stdexcept>  // std::runtime_error
#include <string>     // std::to_string
#include <vector>     // std::vector

#include "wsan/multi/task_allocation.hpp"

namespace wsan {

/// Maximises Eq. 3.5 subject to Eq. 3.6 with binary α_ij (branch and cut, presolved, silent).
/// Throws std::runtime_error when GLPK fails or finds no integer solution.
inline allocation exact_allocation_glpk(const allocation_instance& in) {
  in.validate();
  const int n = int(in.ugvs()), m = int(in.tasks());
  std::unique_ptr<glp_prob, decltype(&glp_delete_prob)> lp(glp_create_prob(), &glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MAX);
  glp_add_rows(lp.get(), n + m);
  for (int i = 1; i <= n; ++i) glp_set_row_bnds(lp.get(), i, GLP_LO, 1.0, 0.0);      // Σ_j α_ij >= 1
  for (int j = 1; j <= m; ++j) glp_set_row_bnds(lp.get(), n + j, GLP_FX, 1.0, 1.0);  // Σ_i α_ij = 1
  glp_add_cols(lp.get(), n * m);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int col = i * m + j + 1;
      glp_set_col_kind(lp.get(), col, GLP_BV);
      glp_set_obj_coef(lp.get(), col, in.utility(std::size_t(i), std::size_t(j)) * in.w[std::size_t(j)]);
      ia.push_back(i + 1), ja.push_back(col), ar.push_back(1.0);
      ia.push_back(n + j + 1), ja.push_back(col), ar.push_back(1.0);
    }
  glp_load_matrix(lp.get(), int(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  const int rc = glp_intopt(lp.get(), &parm);
  if (rc != 0) throw std::runtime_error("allocation: GLPK glp_intopt failed with code " + std::to_string(rc));
  const int st = glp_mip_status(lp.get());
  if (st != GLP_OPT) throw std::runtime_error("allocation: GLPK found no optimal integer solution (status " + std::to_string(st) + ")");
  allocation a;
  a.ugv_of.assign(std::size_t(m), 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      if (std::lround(glp_mip_col_val(lp.get(), i * m + j + 1)) == 1) a.ugv_of[std::size_t(j)] = std::size_t(i);
  a.value = allocation_value(in, a.ugv_of);
  return a;
}

}  // namespace wsan
