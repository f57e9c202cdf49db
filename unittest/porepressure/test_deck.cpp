// The keywords of fix sp/porepressure (sp_deck.h), parsed without a host: what each sets,
// and the ERROR text for bad input. Both hosts' adapters read their decks through it.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "sp_deck.h"

using namespace PoreSP;

namespace {

// parses a keyword line ("n0 0.1 permeability 1e-12 ..."); returns the error text
std::string parse(const std::string &line, Deck &d)
{
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  std::vector<const char *> a;
  for (const std::string &s : w) a.push_back(s.c_str());
  return parse_keywords(static_cast<int>(a.size()), a.data(), d);
}

std::string error_of(const std::string &line)
{
  Deck d;
  return parse(line, d);
}

}  // namespace

TEST(Deck, WhatEachKeywordSets)
{
  Deck d;
  ASSERT_EQ(parse("n0 0.3 permeability 2e-12 kozeny_carman Kf 2.2e9 viscosity 2e-3 Ks 3.7e10 Kd 1.1e10 "
                  "p_ref 1e5 p_init v_ph cavitation -5e4 every 5 geometry_tol 0.05 kernel cubic h 1e-3 "
                  "traction no surface_scale 0.9 k_max 1e-10 gravity 1000 0 0 -9.81 "
                  "drained top 2e5 wall wx drained_wall wx v_pw",
                  d),
            "");
  const Params &P = d.P;
  EXPECT_EQ(P.n0, 0.3);
  EXPECT_EQ(P.k0, 2e-12);
  EXPECT_TRUE(P.kozeny);
  EXPECT_EQ(P.Kf, 2.2e9);
  EXPECT_EQ(P.mu, 2e-3);
  EXPECT_EQ(P.Ks, 3.7e10);
  EXPECT_NEAR(P.alpha, 1.0 - 1.1e10 / 3.7e10, 1e-15);  // alpha = 1 - K_d/K_s
  EXPECT_EQ(P.p_ref, 1e5);
  EXPECT_EQ(d.p_init.var, "ph");
  EXPECT_EQ(P.p_cav, -5e4);
  EXPECT_EQ(d.nevery, 5);
  EXPECT_EQ(P.geometry_tol, 0.05);
  EXPECT_EQ(P.kernel, KERNEL_CUBIC_SPLINE);
  EXPECT_EQ(d.h_abs, 1e-3);
  EXPECT_EQ(d.h_over_d, 0.0);  // h given
  EXPECT_FALSE(P.traction);
  EXPECT_EQ(P.surface_scale, 0.9);
  EXPECT_EQ(P.k_cap, 1e-10);
  EXPECT_EQ(P.rho_f, 1000.0);
  EXPECT_EQ(P.g[2], -9.81);
  ASSERT_EQ(d.drained.size(), 1u);
  EXPECT_EQ(d.drained[0].group, "top");
  EXPECT_EQ(d.drained[0].p.value, 2e5);
  // 'wall wx' then 'drained_wall wx': one wall, upgraded to drained
  ASSERT_EQ(d.walls.size(), 1u);
  EXPECT_TRUE(d.walls[0].drained);
  EXPECT_EQ(d.walls[0].p.var, "pw");
  Deck a;
  ASSERT_EQ(parse("n0 0.3 permeability 2e-12 force adjoint", a), "");
  EXPECT_TRUE(a.P.adjoint);
  Deck g;
  ASSERT_EQ(parse("n0 0.3 permeability 2e-12 force gradient", g), "");
  EXPECT_FALSE(g.P.adjoint);
  Deck im;
  ASSERT_EQ(parse("n0 0.3 permeability 2e-12 diffusion implicit cg_tol 1e-8 cg_maxiter 300", im), "");
  EXPECT_TRUE(im.P.implicit);
  EXPECT_EQ(im.P.cg_tol, 1e-8);
  EXPECT_EQ(im.P.cg_maxiter, 300);
  Deck ex;
  ASSERT_EQ(parse("n0 0.3 permeability 2e-12 diffusion explicit", ex), "");
  EXPECT_FALSE(ex.P.implicit);
}

TEST(Deck, Defaults)
{
  Deck d;
  ASSERT_EQ(parse("n0 0.1 permeability 1e-15", d), "");
  EXPECT_EQ(d.h_over_d, 1.2);
  EXPECT_EQ(d.nevery, 1);
  EXPECT_EQ(d.P.alpha, 1.0);
  EXPECT_TRUE(std::isinf(d.P.Ks));
  EXPECT_EQ(d.P.k_cap, 100.0 * 1e-15);  // k_max defaults to 100 k0
  EXPECT_FALSE(d.P.kozeny);
  EXPECT_TRUE(d.P.traction);
  EXPECT_FALSE(d.P.adjoint);  // force gradient
  EXPECT_LT(d.P.surface_scale, 0.0);  // auto
  EXPECT_EQ(d.P.geometry_tol, 0.0);
  EXPECT_TRUE(d.gravity_fix.empty());
  EXPECT_EQ(d.P.mode, MODE_COUPLED);
  EXPECT_TRUE(std::isnan(d.P.Kd));
  EXPECT_FALSE(d.P.implicit);  // diffusion explicit
  EXPECT_EQ(d.P.cg_tol, 1e-10);
  EXPECT_EQ(d.P.cg_maxiter, 10000);
  Deck m;
  ASSERT_EQ(parse("n0 0.1 permeability 1e-15 mode undrained Kd 1e10", m), "");
  EXPECT_EQ(m.P.mode, MODE_UNDRAINED);
  EXPECT_EQ(m.P.Kd, 1e10);
  ASSERT_EQ(parse("n0 0.1 permeability 1e-15 mode drained drained_wall top 2e6", m), "");
  EXPECT_EQ(m.P.mode, MODE_DRAINED);
  Deck g;
  ASSERT_EQ(parse("n0 0.1 permeability 1e-15 gravity 1000 grav", g), "");
  EXPECT_EQ(g.gravity_fix, "grav");
}

TEST(Deck, ErrorTexts)
{
  const char *base = "n0 0.1 permeability 1e-15 ";
  auto err = [&](const std::string &extra) { return error_of(base + extra); };
  EXPECT_EQ(error_of("permeability 1e-15"), "keyword n0 (initial porosity) is required");
  EXPECT_EQ(error_of("n0 0.1"), "keyword permeability is required");
  EXPECT_EQ(error_of("n0 1.5 permeability 1e-15"), "n0 = 1.5 must lie in (0,1)");
  EXPECT_EQ(err("Kf -1"), "fluid bulk modulus Kf must be > 0, got '-1'");
  EXPECT_EQ(err("Kf 1e5x"), "keyword 'fluid bulk modulus Kf' expects a number, got '1e5x'");
  EXPECT_EQ(err("every 0"), "keyword 'every' expects a positive integer, got '0'");
  EXPECT_EQ(err("every"), "keyword 'every' needs 1 value(s)");
  EXPECT_EQ(err("nosuch 1"), "unknown keyword 'nosuch'");
  EXPECT_EQ(err("traction maybe"), "traction must be yes or no");
  EXPECT_EQ(err("simd fast"), "simd must be auto or off");
  EXPECT_EQ(err("force sum"), "force must be gradient or adjoint");
  EXPECT_EQ(err("force adjoint geometry_tol 0.05"), "force adjoint needs geometry_tol 0 (a new geometry at every update)");
  EXPECT_EQ(err("h 1e-3 h_over_d 1.5"), "give either h or h_over_d, not both");
  EXPECT_EQ(err("cavitation 1e3"), "cavitation pressure must not exceed p_ref");
  EXPECT_EQ(err("k_max 1e-16"), "k_max must not be below the permeability");
  EXPECT_EQ(err("geometry_tol -1"), "geometry_tol must be >= 0 (0: new geometry at every update)");
  EXPECT_EQ(err("gravity -1 0 0 -9.81"), "gravity: the fluid density must be >= 0");
  EXPECT_EQ(err("gravity 1000 0 0"), "keyword 'gravity' needs 4 value(s)");
  EXPECT_EQ(err("drained top nan"), "keyword 'drained' expects a number, got 'nan'");
  EXPECT_EQ(err("mode fast"), "mode 'fast' unknown (coupled, undrained or drained)");
  EXPECT_EQ(err("mode drained wall top"), "mode drained needs a drained boundary (keyword drained or drained_wall)");
  EXPECT_NE(err("gradient symmetric").find("was removed"), std::string::npos);
  EXPECT_EQ(err("diffusion crank"), "diffusion must be explicit or implicit");
  EXPECT_EQ(err("diffusion implicit cg_tol 0"), "cg_tol must lie in (0,1), got '0'");
  EXPECT_EQ(err("diffusion implicit cg_tol 1"), "cg_tol must lie in (0,1), got '1'");
  EXPECT_EQ(err("diffusion implicit cg_tol abc"), "keyword 'cg_tol' expects a number, got 'abc'");
  EXPECT_EQ(err("diffusion implicit cg_maxiter 0"), "keyword 'cg_maxiter' expects a positive integer, got '0'");
  EXPECT_EQ(err("diffusion implicit cg_maxiter 2.5"), "keyword 'cg_maxiter' expects a positive integer, got '2.5'");
  EXPECT_EQ(err("cg_tol 1e-8"), "cg_tol and cg_maxiter need diffusion implicit");
  // Biot: alpha < 1 needs finite grains (alpha = 1 - K_d/K_s); Kd and biot together are checked
  EXPECT_EQ(err("biot 0.7"), "biot < 1 needs a finite grain modulus Ks (alpha = 1 - Kd/Ks; with Ks inf, alpha = 1)");
  EXPECT_EQ(err("biot 1.5"), "biot coefficient must lie in (0,1], got 1.5");
  EXPECT_EQ(err("Ks 3e10 Kd 4e10"), "Kd must be below Ks (alpha = 1 - Kd/Ks > 0)");
  EXPECT_EQ(err("Ks 3e10 Kd 1e10 biot 0.5"), "biot and Kd/Ks disagree (alpha = 1 - Kd/Ks): give one of them");
  EXPECT_EQ(err("Ks 3e10"), "a finite Ks needs Kd (the skeleton's drained bulk modulus) or biot");
  EXPECT_EQ(err("Ks 1e5"), "Ks must exceed Kf (the storage n (1/Kf - 1/Ks) must be positive)");
}
