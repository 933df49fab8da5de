//! The lane-wise setup of GL_TRIANGLES (`Assembler::eight_tris`) against
//! the per-triangle path it replaces: the same triangles, edges, boxes,
//! planes (bit for bit) and bins, on random triangles — tiny and large,
//! degenerate, culled, clipped, off-screen, NaN and out of fixed-point
//! range — under every culling, winding and shading setting.

#![allow(clippy::needless_range_loop)]

use super::*;
use crate::context::Context;
use crate::enums::{Cap, ShadeModel};
use crate::raster::setup::soa::{self, SetupLanes, TriLanes};
use crate::raster::setup::{PlaneSetup, Tri};

/// A small deterministic generator (no dependency).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u32 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 33) as u32
    }
    fn f(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * (self.next() as f32 / u32::MAX as f32)
    }
}

/// Clip-space triangles of every kind, on a viewport of `w`×`h` mapped
/// 1:1 (clip x = 2·px/w − 1).
fn random_tris(rng: &mut Rng, count: usize, w: f32, h: f32) -> Vec<ClipVert<8>> {
    let mut v = Vec::new();
    for _ in 0..count {
        let kind = rng.next() % 16;
        let (cx, cy) = (rng.f(-8.0, w + 8.0), rng.f(-8.0, h + 8.0));
        let r = match kind {
            0..=7 => rng.f(0.3, 2.5),
            8..=10 => rng.f(2.0, 40.0),
            11 => rng.f(50.0, 2.0 * w),
            _ => rng.f(0.5, 6.0),
        };
        let a0 = rng.f(0.0, std::f32::consts::TAU);
        let z = rng.f(-1.2, 1.2);
        for k in 0..3 {
            let a = a0 + 2.094_395_1 * k as f32 + rng.f(-0.5, 0.5);
            let (mut px, mut py) = (cx + r * a.cos(), cy + r * a.sin());
            if kind == 12 {
                // Degenerate: on one line (zero snapped area), or a needle
                // whose float area cancels to 0 though its snapped area
                // does not (then setup drops it for its infinite 1/area).
                let d = [0.0, 1.0, 2.0][k];
                px = cx + d * 19.37;
                py = cy + d * 7.11;
                if a0 < 3.0 && k == 2 {
                    px += 1.0 / 1024.0;
                }
            }
            // Snapped to a 1/64 px grid now and then: ties in the snap and
            // vertices exactly on pixel centres.
            if kind == 13 {
                px = (px * 64.0).round() / 64.0;
                py = (py * 64.0).round() / 64.0;
            }
            let wc = if kind == 14 { rng.f(0.2, 3.0) } else { 1.0 };
            let mut clip = [
                (2.0 * px / w - 1.0) * wc,
                (2.0 * py / h - 1.0) * wc,
                z * wc,
                wc,
            ];
            if kind == 15 && k == 1 {
                // w = 0 at the origin: inside every plane, NaN in the window.
                clip = [0.0, 0.0, 0.0, 0.0];
            }
            let mut a = [0.0f32; 8];
            for c in a.iter_mut().take(4) {
                *c = rng.f(0.0, 1.0);
            }
            v.push(ClipVert { clip, v: a });
        }
    }
    v
}

/// Everything a triangle leaves in the scene, as bits.
fn scene_bits(s: &Scene) -> (Vec<Vec<u64>>, Vec<[u32; 3]>, String) {
    let pb = |p: &Plane| [p.a0.to_bits(), p.dadx.to_bits(), p.dady.to_bits()];
    let tris = s
        .tris
        .iter()
        .map(|t: &Tri| {
            let mut b: Vec<u64> = t
                .edges
                .iter()
                .flat_map(|e| [e.a as u64, e.b as u64, e.c as u64])
                .collect();
            b.extend([t.bbox.x0, t.bbox.y0, t.bbox.x1, t.bbox.y1].map(|c| c as u64));
            b.extend(pb(&t.z).map(u64::from));
            b.extend(pb(&t.oow).map(u64::from));
            b.extend([t.planes as u64, t.flat as u64, t.state as u64, t.aa as u64]);
            b
        })
        .collect();
    let planes = s.planes.iter().map(pb).collect();
    (tris, planes, format!("{:?}", s.bins))
}

/// The scene of `verts` drawn as GL_TRIANGLES lane-wise (`true`) or per
/// triangle.
fn assemble(ctx: &Context, ps: &PrimState, verts: &[ClipVert<8>], lanewise: bool) -> Scene {
    let mut scene = Scene::new(&ctx.fb);
    let mut asm = Assembler::new(ps, &mut scene);
    if lanewise {
        asm.run_modes::<8, true>(Primitive::Triangles, verts);
    } else {
        asm.run_modes::<8, false>(Primitive::Triangles, verts);
    }
    scene
}

#[test]
fn lanewise_triangles_match_per_triangle_setup() {
    let (w, h) = (96, 64);
    let mut ctx = Context::builder(w, h).threads(1).build().unwrap();
    let mut rng = Rng(7);
    let mut lanewise_tris = 0;
    for case in 0..48 {
        let cull = case % 4;
        if cull == 0 {
            ctx.disable(Cap::CullFace).unwrap();
        } else {
            ctx.enable(Cap::CullFace).unwrap();
            let f = [Face::Front, Face::Back, Face::FrontAndBack][cull - 1];
            ctx.cull_face(f).unwrap();
        }
        let ff = if case / 4 % 2 == 0 {
            FrontFace::Ccw
        } else {
            FrontFace::Cw
        };
        ctx.front_face(ff).unwrap();
        let flat = case / 8 % 2 == 1;
        ctx.shade_model(if flat {
            ShadeModel::Flat
        } else {
            ShadeModel::Smooth
        })
        .unwrap();
        // A scissor rectangle now and then: boxes that miss it are empty.
        if case / 16 == 1 {
            ctx.enable(Cap::ScissorTest).unwrap();
            ctx.scissor(20, 10, 30, 20).unwrap();
        } else {
            ctx.disable(Cap::ScissorTest).unwrap();
        }
        let mut ps = ctx.prim_state();
        if case / 16 == 2 {
            // A viewport of 2²¹ px: snapped coordinates beyond the fixed-
            // point range, which the lanes leave to the scalar code.
            ps.viewport = [-1_048_576.0, -1_048_576.0, 2_097_152.0, 2_097_152.0];
        }
        // Not a multiple of eight: the last triangles take `tri` alone.
        let verts = random_tris(&mut rng, 203, w as f32, h as f32);
        let a = assemble(&ctx, &ps, &verts, true);
        let b = assemble(&ctx, &ps, &verts, false);
        assert_eq!(scene_bits(&a), scene_bits(&b), "case {case}");
        lanewise_tris += a.tris.len();
    }
    // The cases draw something.
    assert!(lanewise_tris > 1000, "{lanewise_tris}");
}

/// Scalar `PlaneSetup` planes of lane `l` of `t` (setup order as `swap`).
fn scalar_planes(t: &TriLanes, swap: bool, l: usize) -> Option<Vec<Plane>> {
    let o = if swap { [1, 0, 2] } else { [0, 1, 2] };
    let ps = PlaneSetup::new(o.map(|k| t.x[k][l]), o.map(|k| t.y[k][l]))?;
    let mut p = vec![
        ps.plane(o.map(|k| t.z[k][l])),
        ps.plane(o.map(|k| t.oow[k][l])),
    ];
    for c in 0..4 {
        p.push(ps.plane(o.map(|k| t.rgba[k][c][l] * t.oow[k][l])));
    }
    Some(p)
}

fn lane_planes(r: &SetupLanes, l: usize) -> Option<Vec<Plane>> {
    r.ok[l].then(|| {
        let mut p = vec![r.z.get(l), r.oow.get(l)];
        p.extend(r.rgba.iter().map(|c| c.get(l)));
        p
    })
}

#[test]
fn lane_snap_and_planes_match_scalar() {
    let mut rng = Rng(11);
    let bits = |p: Option<Vec<Plane>>| {
        p.map(|v| {
            v.iter()
                .map(|p| [p.a0.to_bits(), p.dadx.to_bits(), p.dady.to_bits()])
                .collect::<Vec<_>>()
        })
    };
    for round in 0..2000 {
        let mut t = TriLanes::default();
        for l in 0..soa::LANES {
            let scale = [1.0, 30.0, 1.0e4, 3.0e6][round % 4];
            let (cx, cy) = (rng.f(0.0, 640.0), rng.f(0.0, 480.0));
            for k in 0..3 {
                t.x[k][l] = cx + rng.f(-scale, scale);
                t.y[k][l] = cy + rng.f(-scale, scale);
                t.z[k][l] = rng.f(0.0, 1.0);
                t.oow[k][l] = rng.f(0.1, 4.0);
                for c in 0..4 {
                    t.rgba[k][c][l] = rng.f(0.0, 1.0);
                }
            }
            match rng.next() % 8 {
                // Repeated vertices: zero area, infinite 1/area.
                0 => {
                    t.x[1][l] = t.x[0][l];
                    t.y[1][l] = t.y[0][l];
                }
                1 => t.x[2][l] = f32::NAN,
                2 => t.y[0][l] = f32::INFINITY,
                // Exactly half-way between 1/256 steps: ties to even.
                3 => t.x[0][l] = 100.5 + 1.5 / 256.0,
                _ => {}
            }
        }
        let s = soa::snap_lanes(&t);
        // A clip rectangle that some boxes miss or straddle.
        let clip = [
            Rect {
                x0: 0,
                y0: 0,
                x1: 640,
                y1: 480,
            },
            Rect {
                x0: 100,
                y0: 50,
                x1: 300,
                y1: 200,
            },
        ][round / 4 % 2];
        let e = soa::edges_lanes(&s, clip);
        let swap: [bool; soa::LANES] = std::array::from_fn(|_| rng.next() % 2 == 1);
        let r = soa::setup_lanes(&t, &swap);
        for l in 0..soa::LANES {
            let sx = [0, 1, 2].map(|k| setup::snap(t.x[k][l]));
            let sy = [0, 1, 2].map(|k| setup::snap(t.y[k][l]));
            let ok = sx.iter().chain(&sy).all(|c| c.abs() <= 1 << 28)
                && [0, 1, 2]
                    .iter()
                    .all(|&k| !t.x[k][l].is_nan() && !t.y[k][l].is_nan());
            assert_eq!(s.ok[l], ok, "round {round} lane {l}");
            if ok {
                for k in 0..3 {
                    assert_eq!(s.sx[k][l] as i64, sx[k]);
                    assert_eq!(s.sy[k][l] as i64, sy[k]);
                }
                // The integer part: area, edges and box as `edges_bbox`
                // makes them, or dropped where it drops the triangle.
                let sn = setup::Snapped::from_fixed(sx, sy);
                assert_eq!(e.area[l], sn.area, "round {round} lane {l}");
                let want = setup::edges_bbox(&sn, clip);
                assert_eq!(e.ok[l].then(|| e.get(l)), want, "round {round} lane {l}");
            }
            assert_eq!(
                bits(lane_planes(&r, l)),
                bits(scalar_planes(&t, swap[l], l)),
                "round {round} lane {l}"
            );
        }
    }
}

#[test]
fn view_code_matches_scalar() {
    let mut rng = Rng(5);
    let special = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
    ];
    for round in 0..20000 {
        let mut c: [f32; 4] = std::array::from_fn(|_| rng.f(-2.0, 2.0));
        if round % 2 == 0 {
            // Special values and coordinates on the planes (d = ±0).
            let i = (rng.next() % 4) as usize;
            c[i] = special[(rng.next() % special.len() as u32) as usize];
            let j = (rng.next() % 3) as usize;
            if rng.next().is_multiple_of(2) {
                c[j] = if rng.next().is_multiple_of(2) {
                    c[3]
                } else {
                    -c[3]
                };
            }
        }
        assert_eq!(super::view_code(&c), super::view_code_scalar(&c), "{c:?}");
    }
}

#[test]
fn transpose_lanes_matches_scalar() {
    let mut rng = Rng(9);
    for _ in 0..100 {
        let recs: [[f32; 4]; soa::LANES] =
            std::array::from_fn(|_| std::array::from_fn(|_| rng.f(-10.0, 10.0)));
        let want = soa::transpose_lanes_scalar(recs);
        for (j, col) in want.iter().enumerate() {
            for (l, v) in col.iter().enumerate() {
                assert_eq!(v.to_bits(), recs[l][j].to_bits());
            }
        }
        #[cfg(target_arch = "x86_64")]
        if is_x86_feature_detected!("avx") {
            // SAFETY: the CPU has AVX (checked just above).
            let got = unsafe { soa::transpose_lanes(recs) };
            assert_eq!(
                got.map(|c| c.map(f32::to_bits)),
                want.map(|c| c.map(f32::to_bits))
            );
        }
    }
}
