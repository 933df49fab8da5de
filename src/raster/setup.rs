//! Primitive setup in llvmpipe's arithmetic (FINDINGS §0.1): vertices
//! snapped to 1/256 px for coverage, fixed-point edge functions with the
//! bottom-left fill rule, and float attribute planes from the unsnapped
//! positions, perspective-correct through 1/w.

use crate::math::rne;

#[path = "setup_soa.rs"]
pub mod soa;

/// Texture units whose coordinates the rasterizer interpolates.
pub const TEX_UNITS: usize = 4;

/// Number of attribute slots of a vertex (see [`slot`]).
pub const NV: usize = slot::TEX + 4 * TEX_UNITS;

/// Where the attributes of a vertex live in `WinVert::v` (and the
/// transform stage's `ClipVert::v`).
pub mod slot {
    /// Primary colour RGBA.
    pub const COLOR: usize = 0;
    /// Secondary colour RGB (GL 1.5 §3.9 colour sum).
    pub const SECONDARY: usize = 4;
    /// The fog distance: |z_eye| or the fog coordinate (§3.10).
    pub const FOG: usize = 7;
    /// Texture coordinates (s, t, r, q) of unit u at `TEX + 4u`.
    pub const TEX: usize = 8;
}

/// The attributes a primitive interpolates, which decides its planes:
/// primary RGBA, secondary RGB with the colour sum, s t r q per textured
/// unit — in that order in the scene's plane pool.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Varyings {
    pub color_sum: bool,
    /// Bit u: unit u samples a texture.
    pub tex_units: u8,
    /// The fog distance (slot [`slot::FOG`]) is interpolated; its plane
    /// is the last.
    pub fog: bool,
}

impl Varyings {
    /// Colour planes: 4, or 7 with the colour sum.
    #[inline]
    pub fn color_planes(&self) -> usize {
        if self.color_sum {
            7
        } else {
            4
        }
    }

    /// Number of planes.
    #[inline]
    pub fn count(&self) -> usize {
        self.color_planes() + 4 * self.tex_units.count_ones() as usize + self.fog as usize
    }

    /// The plane of the fog distance, if fog is on.
    #[inline]
    pub fn fog_plane(&self) -> Option<usize> {
        self.fog.then(|| self.count() - 1)
    }

    /// The attribute slot of each plane, in plane order.
    pub fn slots(&self) -> impl Iterator<Item = usize> + '_ {
        let units = (0..TEX_UNITS).filter(|u| self.tex_units & (1 << u) != 0);
        (0..self.color_planes())
            .chain(units.flat_map(|u| (0..4).map(move |k| slot::TEX + 4 * u + k)))
            .chain(self.fog.then_some(slot::FOG))
    }
}

/// The fragment colour of constant attributes, without fog: primary
/// plus (with the colour sum) secondary RGB.
pub fn flat_rgba(v: &[f32], sum: bool) -> [u8; 4] {
    super::fragment::fragment_color(|k| v[k], sum, None)
}

/// A vertex in raster space: x right, y down, pixel centres at +0.5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WinVert {
    pub x: f32,
    pub y: f32,
    /// Window z in [0,1] (before clamping).
    pub z: f32,
    /// 1 / w_clip.
    pub oow: f32,
}

/// The attributes of a vertex ([`slot`] layout), not yet divided by w.
pub type Attrs = [f32; NV];

/// An attribute plane: value at integer raster (x, y) =
/// `fma(dady, y, fma(dadx, x, a0))` (origin at the centre of pixel (0,0)).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Plane {
    pub a0: f32,
    pub dadx: f32,
    pub dady: f32,
}

impl Plane {
    #[inline(always)]
    pub fn eval(&self, x: f32, y: f32) -> f32 {
        self.dady.mul_add(y, self.dadx.mul_add(x, self.a0))
    }
}

/// Precomputed terms shared by every plane of one triangle (lp_make_plane).
pub(crate) struct PlaneSetup {
    x0c: f32,
    y0c: f32,
    dx01o: f32,
    dy01o: f32,
    dx20o: f32,
    dy20o: f32,
}

impl PlaneSetup {
    #[inline(always)]
    pub(crate) fn new(x: [f32; 3], y: [f32; 3]) -> Option<Self> {
        let dx01 = x[0] - x[1];
        let dy01 = y[0] - y[1];
        let dx20 = x[2] - x[0];
        let dy20 = y[2] - y[0];
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0f32 / (e - f);
        if !ooa.is_finite() {
            return None;
        }
        Some(PlaneSetup {
            x0c: x[0] - 0.5,
            y0c: y[0] - 0.5,
            dx01o: dx01 * ooa,
            dy01o: dy01 * ooa,
            dx20o: dx20 * ooa,
            dy20o: dy20 * ooa,
        })
    }

    #[inline(always)]
    pub(crate) fn plane(&self, a: [f32; 3]) -> Plane {
        let da01 = a[0] - a[1];
        let da20 = a[2] - a[0];
        let dadx = da01 * self.dy20o - da20 * self.dy01o;
        let dady = da20 * self.dx01o - da01 * self.dx20o;
        let s = dadx * self.x0c + dady * self.y0c;
        Plane {
            a0: a[0] - s,
            dadx,
            dady,
        }
    }
}

/// One edge function E(x, y) = a·x + b·y + c over integer pixel indices;
/// the pixel is inside the edge when E ≥ 0 (the fill rule is folded into c).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    pub a: i64,
    pub b: i64,
    pub c: i64,
}

impl Edge {
    #[inline(always)]
    pub fn eval(&self, x: i32, y: i32) -> i64 {
        self.a * x as i64 + self.b * y as i64 + self.c
    }
}

/// Inclusive-exclusive pixel rectangle in raster coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Rect {
    pub fn intersect(&self, o: &Rect) -> Rect {
        Rect {
            x0: self.x0.max(o.x0),
            y0: self.y0.max(o.y0),
            x1: self.x1.min(o.x1),
            y1: self.y1.min(o.y1),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.x0 >= self.x1 || self.y0 >= self.y1
    }
}

/// A set-up convex primitive of `E` edges (triangles; lines, which
/// llvmpipe rasterizes as quadrilaterals), ready to rasterize in any tile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prim<const E: usize> {
    pub edges: [Edge; E],
    pub bbox: Rect,
    pub z: Plane,
    pub oow: Plane,
    /// First of its attribute planes in the scene's pool (`Varyings`
    /// order): attribute·(1/w), divided by the 1/w plane per pixel — except
    /// the colour planes of a flat triangle, which are constants.
    pub planes: u32,
    /// Flat shading: the colour planes hold the provoking vertex's colours.
    pub flat: bool,
    pub state: u32,
    /// Antialiasing coverage applied to the fragment's alpha (smooth
    /// lines and points): the index of its [`Aa`] in the scene's `aa`
    /// list, or [`NO_AA`]. Kept out of line: only smooth lines and points
    /// have one, and it would make every triangle a quarter larger.
    pub aa: u32,
}

/// [`Prim::aa`] of a primitive without antialiasing coverage.
pub const NO_AA: u32 = u32::MAX;

/// A set-up triangle.
pub type Tri = Prim<3>;
/// A set-up line: the quadrilateral llvmpipe rasterizes (GL 1.5 §3.4).
pub type Quad = Prim<4>;

/// Antialiasing of the triangles Mesa's draw module makes of smooth
/// lines and points (draw_pipe_aaline / draw_pipe_aapoint): a coverage
/// attribute interpolated linearly (no 1/w) over the triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Aa {
    /// Smooth line (GL 1.5 §3.4.2): `u` runs across the line (±hw at the
    /// quad's long sides), `v` along it (±hl at its ends); the alpha is
    /// multiplied by `sat(hw − |u|) · sat(hl − |v|) · min(1, (2·hl − 1)/hl)`.
    /// The last factor, which dims lines shorter than a pixel, was fitted
    /// to Mesa 22.3 (length p < 1: p/(p+1) at the start pixel, exactly).
    Line {
        u: Plane,
        v: Plane,
        hw: f32,
        hl: f32,
    },
    /// Smooth point (GL 1.5 §3.3.2): (s, t) run over −1..1 across the
    /// square; fragments with d = s² + t² > 1 are discarded, and those with
    /// d ≤ k get alpha · (1 − d)/(1 − k), as Mesa 22's NIR lowering does
    /// (its selection is the reverse of the TGSI one: the rim keeps its
    /// alpha, the centre is scaled up, and the result is clamped).
    Point { s: Plane, t: Plane, k: f32 },
}

impl Aa {
    /// The alpha factor at integer raster (x, y), or None to discard; `w`
    /// is the fragment's w (the reciprocal of the interpolated 1/w).
    #[inline]
    pub fn coverage(&self, x: f32, y: f32, w: f32) -> Option<f32> {
        let sat = |v: f32| v.clamp(0.0, 1.0);
        match *self {
            Aa::Line { u, v, hw, hl } => {
                // Perspective-correct, as llvmpipe interpolates the aaline
                // stage's coverage attribute: the planes are of u/w, l/w.
                let cu = sat(hw - (u.eval(x, y) * w).abs());
                let cv = sat(hl - (v.eval(x, y) * w).abs());
                Some(cu * (cv * ((hl * 2.0 - 1.0) / hl).min(1.0)))
            }
            Aa::Point { s, t, k } => {
                let (s, t) = (s.eval(x, y), t.eval(x, y));
                let d = s * s + t * t;
                if d > 1.0 {
                    None
                } else if k >= d {
                    Some((1.0 - d) * (1.0 / (1.0 - k)))
                } else {
                    Some(1.0)
                }
            }
        }
    }
}

/// The alpha of `rgba` multiplied by an antialiasing coverage `c`
/// (GL 1.5 §3.11: coverage times the fragment's alpha), clamped.
#[inline]
pub fn apply_coverage(mut rgba: [u8; 4], c: f32) -> [u8; 4] {
    rgba[3] = crate::math::unorm8(rgba[3] as f32 * (1.0 / 255.0) * c);
    rgba
}

/// A linear (not perspective-corrected) plane of `a` over a triangle, in
/// the setup order [`setup_tri`] uses, for attributes Mesa interpolates
/// with TGSI_INTERPOLATE_LINEAR.
pub fn linear_plane(v: &[WinVert; 3], a: [f32; 3]) -> Option<Plane> {
    let ord = if snapped_area(v) > 0 {
        [0, 1, 2]
    } else {
        [1, 0, 2]
    };
    let ps = PlaneSetup::new(ord.map(|i| v[i].x), ord.map(|i| v[i].y))?;
    Some(ps.plane(ord.map(|i| a[i])))
}

/// Snap a raster coordinate to 1/256 px relative to the centre of pixel 0:
/// `rne((v − 0.5)·256)` (FINDINGS §1.3).
#[inline(always)]
pub fn snap(v: f32) -> i64 {
    rne((v - 0.5) * 256.0) as i64
}

/// Largest |snapped coordinate| setup accepts (keeps edge products in i64).
pub(crate) const MAX_FIXED: i64 = 1 << 28;

/// The signed area (×2, in 1/256² px) of the snapped triangle with the
/// formula llvmpipe uses; > 0 means counter-clockwise in GL window space.
#[inline]
pub fn snapped_area(v: &[WinVert; 3]) -> i64 {
    let (x0, x1, x2) = (snap(v[0].x), snap(v[1].x), snap(v[2].x));
    let (y0, y1, y2) = (snap(v[0].y), snap(v[1].y), snap(v[2].y));
    (x0 - x1) * (y2 - y0) - (x2 - x0) * (y0 - y1)
}

/// ⌊a / 256⌋: an arithmetic shift (what `a.div_euclid(256)` computes,
/// without its remainder correction).
#[inline(always)]
fn floor_256(a: i64) -> i64 {
    a >> 8
}

/// ⌈a / 256⌉.
#[inline(always)]
fn ceil_256(a: i64) -> i64 {
    -((-a) >> 8)
}

/// The pixels whose centres a polygon with snapped vertices (`sx`, `sy`)
/// can cover: its bounding box, pixel centres at multiples of 256.
pub(crate) fn snapped_bbox(sx: &[i64], sy: &[i64]) -> Rect {
    let minx = *sx.iter().min().unwrap_or(&0);
    let maxx = *sx.iter().max().unwrap_or(&0);
    let miny = *sy.iter().min().unwrap_or(&0);
    let maxy = *sy.iter().max().unwrap_or(&0);
    Rect {
        x0: ceil_256(minx) as i32,
        y0: ceil_256(miny) as i32,
        x1: floor_256(maxx) as i32 + 1,
        y1: floor_256(maxy) as i32 + 1,
    }
}

/// The edge functions of a convex polygon with snapped vertices, edge i
/// from vertex i to vertex i+1, oriented so that the interior is positive;
/// `ccw` is the orientation with the sign of [`snapped_area`] (> 0).
pub(crate) fn make_edges<const E: usize>(sx: &[i64; E], sy: &[i64; E], ccw: bool) -> [Edge; E] {
    let sign = if ccw { -1 } else { 1 };
    std::array::from_fn(|i| {
        let j = (i + 1) % E;
        edge(sx[i], sy[i], sx[j], sy[j], sign)
    })
}

/// The edge function from snapped vertex i to vertex j; `sign` is −1 for
/// a counter-clockwise polygon (area > 0), else 1.
#[inline(always)]
fn edge(sxi: i64, syi: i64, sxj: i64, syj: i64, sign: i64) -> Edge {
    let dx = sxj - sxi;
    let dy = syj - syi;
    // E(P) = dx·(P.y − Pi.y) − dy·(P.x − Pi.x), P in 1/256 units.
    let a = -dy * sign;
    let b = dx * sign;
    let mut c = (dy * sxi - dx * syi) * sign;
    // Fill rule (FINDINGS §1.2): a centre exactly on the edge is inside
    // iff the interior lies on the +x side, or, for a horizontal edge,
    // on the GL +y side (raster −y).
    // (`&`/`|` rather than `&&`/`||`: edge directions are random, so a
    // branch here is mispredicted half the time.)
    let tie_in = (a > 0) | ((a == 0) & (b < 0));
    c -= (!tie_in) as i64;
    Edge {
        a: a * 256,
        b: b * 256,
        c,
    }
}

/// A triangle's vertices snapped to 1/256 px and its signed area
/// ([`snapped_area`]'s formula): what culling and setup both need, so
/// computed once.
#[derive(Clone, Copy, Debug)]
pub struct Snapped {
    pub sx: [i64; 3],
    pub sy: [i64; 3],
    pub area: i64,
}

impl Snapped {
    #[inline(always)]
    pub fn new(v: &[WinVert; 3]) -> Self {
        let sx = [snap(v[0].x), snap(v[1].x), snap(v[2].x)];
        let sy = [snap(v[0].y), snap(v[1].y), snap(v[2].y)];
        Self::from_fixed(sx, sy)
    }

    /// The triangle of vertices already snapped (`sx`, `sy`).
    #[inline(always)]
    pub fn from_fixed(sx: [i64; 3], sy: [i64; 3]) -> Self {
        let area = (sx[0] - sx[1]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[0] - sy[1]);
        Snapped { sx, sy, area }
    }
}

/// The integer part of triangle setup: the edge functions and the pixel
/// bounding box within `clip`, or None for a triangle too large for fixed
/// point, of zero area or covering no pixel of `clip`.
#[inline(always)]
pub fn edges_bbox(s: &Snapped, clip: Rect) -> Option<([Edge; 3], Rect)> {
    let Snapped { sx, sy, area } = *s;
    let big = |c: i64| c.abs() > MAX_FIXED;
    if big(sx[0]) | big(sx[1]) | big(sx[2]) | big(sy[0]) | big(sy[1]) | big(sy[2]) {
        return None;
    }
    if area == 0 {
        return None;
    }
    let bb = bbox3(&sx, &sy).intersect(&clip);
    if bb.is_empty() {
        return None;
    }
    let sign = if area > 0 { -1 } else { 1 };
    let edges = [
        edge(sx[0], sy[0], sx[1], sy[1], sign),
        edge(sx[1], sy[1], sx[2], sy[2], sign),
        edge(sx[2], sy[2], sx[0], sy[0], sign),
    ];
    Some((edges, bb))
}

/// Sets up a triangle, appending its attribute planes to `pool`. `flat`
/// is the provoking vertex's attributes under GL_FLAT. Returns None for
/// degenerate or fully clipped triangles (and then adds no planes).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn setup_tri(
    v: &[WinVert; 3],
    a: [&[f32]; 3],
    flat: Option<&[f32]>,
    var: &Varyings,
    offset: Option<(f32, f32)>,
    clip: Rect,
    state: u32,
    pool: &mut Vec<Plane>,
) -> Option<Tri> {
    setup_snapped(&Snapped::new(v), v, a, flat, var, offset, clip, state, pool)
}

/// [`setup_tri`] of a triangle already snapped (`s` is `Snapped::new(v)`).
/// Written without array `map`s and iterator chains: this runs for every
/// triangle, and the arithmetic is the same operation for operation.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn setup_snapped(
    s: &Snapped,
    v: &[WinVert; 3],
    a: [&[f32]; 3],
    flat: Option<&[f32]>,
    var: &Varyings,
    offset: Option<(f32, f32)>,
    clip: Rect,
    state: u32,
    pool: &mut Vec<Plane>,
) -> Option<Tri> {
    let (edges, bb) = edges_bbox(s, clip)?;
    let area = s.area;

    // Attribute planes in setup order (v1, v0, v2 when the area is negative).
    let (i0, i1) = if area > 0 { (0, 1) } else { (1, 0) };
    let o = [v[i0], v[i1], v[2]];
    let ao = [a[i0], a[i1], a[2]];
    let ps = PlaneSetup::new([o[0].x, o[1].x, o[2].x], [o[0].y, o[1].y, o[2].y])?;
    let mut z = ps.plane([o[0].z, o[1].z, o[2].z]);
    if let Some((factor, units)) = offset {
        // §3.5.5 with llvmpipe's constants (FINDINGS §3.5): the maximum
        // depth slope times factor, plus 2 LSB of Z24 per unit, added to
        // the interpolated z before quantization.
        z.a0 += factor * z.dadx.abs().max(z.dady.abs()) + units * (2.0 / 16_777_215.0);
    }
    let oow = ps.plane([o[0].oow, o[1].oow, o[2].oow]);
    let start = pool.len() as u32;
    push_planes(&ps, &o, ao, flat, var, pool);
    Some(Tri {
        edges,
        bbox: bb,
        z,
        oow,
        planes: start,
        flat: flat.is_some(),
        state,
        aa: NO_AA,
    })
}

/// [`snapped_bbox`] of three vertices.
#[inline(always)]
fn bbox3(sx: &[i64; 3], sy: &[i64; 3]) -> Rect {
    let minx = sx[0].min(sx[1]).min(sx[2]);
    let maxx = sx[0].max(sx[1]).max(sx[2]);
    let miny = sy[0].min(sy[1]).min(sy[2]);
    let maxy = sy[0].max(sy[1]).max(sy[2]);
    Rect {
        x0: ceil_256(minx) as i32,
        y0: ceil_256(miny) as i32,
        x1: floor_256(maxx) as i32 + 1,
        y1: floor_256(maxy) as i32 + 1,
    }
}

/// The plane of attribute slot `k`, perspective-corrected (a·(1/w)) over
/// the vertices in setup order.
#[inline(always)]
fn attr_plane(ps: &PlaneSetup, o: &[WinVert; 3], ao: [&[f32]; 3], k: usize) -> Plane {
    ps.plane([
        ao[0][k] * o[0].oow,
        ao[1][k] * o[1].oow,
        ao[2][k] * o[2].oow,
    ])
}

/// [`attr_plane`] of colour component `k` from fixed-size colour arrays.
#[inline(always)]
fn rgba_plane(ps: &PlaneSetup, c: [&[f32; 4]; 3], w: [f32; 3], k: usize) -> Plane {
    ps.plane([c[0][k] * w[0], c[1][k] * w[1], c[2][k] * w[2]])
}

/// Appends the attribute planes of a triangle in [`Varyings::slots`]
/// order: the colour planes (constants under flat shading), each textured
/// unit's s t r q, the fog distance. Written as plain loops rather than
/// through `slots()`: this runs for every triangle.
#[inline(always)]
fn push_planes(
    ps: &PlaneSetup,
    o: &[WinVert; 3],
    ao: [&[f32]; 3],
    flat: Option<&[f32]>,
    var: &Varyings,
    pool: &mut Vec<Plane>,
) {
    pool.reserve(var.count());
    let ncol = var.color_planes();
    match flat {
        Some(c) => {
            for &a0 in &c[..ncol] {
                pool.push(Plane {
                    a0,
                    dadx: 0.0,
                    dady: 0.0,
                });
            }
        }
        // RGBA alone, the usual case: four planes from fixed-size arrays
        // (one bounds check each), one copy.
        None if ncol == 4 => {
            let c: [&[f32; 4]; 3] = [
                ao[0][..4].try_into().unwrap(),
                ao[1][..4].try_into().unwrap(),
                ao[2][..4].try_into().unwrap(),
            ];
            let w = [o[0].oow, o[1].oow, o[2].oow];
            pool.extend_from_slice(&[
                rgba_plane(ps, c, w, 0),
                rgba_plane(ps, c, w, 1),
                rgba_plane(ps, c, w, 2),
                rgba_plane(ps, c, w, 3),
            ]);
        }
        None => {
            for k in slot::COLOR..slot::COLOR + ncol {
                pool.push(attr_plane(ps, o, ao, k));
            }
        }
    }
    let mut m = var.tex_units & ((1 << TEX_UNITS) - 1);
    while m != 0 {
        let u = m.trailing_zeros() as usize;
        m &= m - 1;
        for j in 0..4 {
            pool.push(attr_plane(ps, o, ao, slot::TEX + 4 * u + j));
        }
    }
    if var.fog {
        pool.push(attr_plane(ps, o, ao, slot::FOG));
    }
}

/// A set-up point of integer size 1 (GL 1.5 §3.3): the pixel containing it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// The pixels it covers (raster coordinates), already clipped.
    pub rect: Rect,
    pub z: f32,
    /// The vertex's attributes.
    pub attrs: Attrs,
    pub state: u32,
}

/// A coordinate in 1/256 px relative to the centre of pixel 0 as
/// lp_setup_point and lp_setup_line snap point centres and line corners:
/// `(v − ½)·256` by `util_iround`, which on x86-64 is C's `(int)(f ± 0.5f)`,
/// rounding half away from zero (measured at exact ties: x.998046875 snaps
/// up in x; in y, raster space runs the other way and it does not), where
/// triangle vertices round half to even (`snap`).
#[inline]
pub(crate) fn snap_iround(v: f32) -> i64 {
    let a = (v - 0.5) * 256.0;
    if a >= 0.0 {
        (a + 0.5) as i64
    } else {
        (a - 0.5) as i64
    }
}

/// The pixel range a non-antialiased point of side `s` covers along one
/// axis at the snapped GL coordinate `q` (FINDINGS §4.1): odd sides centre on the
/// pixel containing the point, even ones on the nearest pixel corner.
fn point_span(q: i64, s: i32) -> (i32, i32) {
    // With c ≈ q/256 + ½ (q snapped by `snap`): ⌊c⌋ = ⌊(q + 128)/256⌋ and
    // ⌊c + ½⌋ = ⌊q/256⌋ + 1.
    if s % 2 == 1 {
        let p = ((q + 128) >> 8) as i32;
        (p - (s - 1) / 2, p + (s - 1) / 2)
    } else {
        let p = ((q >> 8) + 1) as i32;
        (p - s / 2, p + s / 2 - 1)
    }
}

/// The integer side of a point of size `size` (GL 1.5 §3.3): rounded
/// half down as llvmpipe does (1.5 → 1, 1.75 → 2, 2.5 → 2), 1..=255.
pub fn point_side(size: f32) -> i32 {
    ((size - 0.5).ceil() as i32).clamp(1, 255)
}

/// Sets up a non-antialiased point of size `size` at a raster-space vertex.
#[allow(clippy::too_many_arguments)]
pub fn setup_point(
    v: &WinVert,
    attrs: &[f32],
    size: f32,
    clip: Rect,
    fb_h: i32,
    state: u32,
) -> Option<Point> {
    if !(v.x.is_finite() && v.y.is_finite()) || v.x.abs() > 1.0e6 || v.y.abs() > 1.0e6 {
        return None;
    }
    let s = point_side(size);
    // llvmpipe snaps the centre to 1/256 px first, in raster space (y
    // down): 10.9981 is in pixel 11, 10.998 in pixel 10 (measured). The GL
    // row coordinate is then exact in the same units.
    let qx = snap_iround(v.x);
    let qy = (fb_h as i64 - 1) * 256 - snap_iround(v.y);
    let (gx0, gx1) = point_span(qx, s);
    let (gy0, gy1) = point_span(qy, s);
    // GL rows gy ↔ raster rows fb_h − 1 − gy.
    let rect = Rect {
        x0: gx0,
        x1: gx1 + 1,
        y0: fb_h - 1 - gy1,
        y1: fb_h - gy0,
    }
    .intersect(&clip);
    if rect.is_empty() {
        return None;
    }
    Some(Point {
        rect,
        z: v.z,
        // llvmpipe interpolates a point's attributes like any others:
        // a·(1/w) times the reciprocal of 1/w, which need not give a back.
        attrs: std::array::from_fn(|k| {
            let a = attrs.get(k).copied().unwrap_or(0.0);
            if v.oow.is_finite() && v.oow != 0.0 {
                (a * v.oow) * (1.0 / v.oow)
            } else {
                a
            }
        }),
        state,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: f32, y: f32) -> WinVert {
        WinVert {
            x,
            y,
            z: 0.5,
            oow: 1.0,
        }
    }

    const ONES: Attrs = [1.0; NV];

    const BIG: Rect = Rect {
        x0: 0,
        y0: 0,
        x1: 64,
        y1: 64,
    };

    fn covered(t: &Tri) -> Vec<(i32, i32)> {
        let mut v = Vec::new();
        for y in t.bbox.y0..t.bbox.y1 {
            for x in t.bbox.x0..t.bbox.x1 {
                if t.edges.iter().all(|e| e.eval(x, y) >= 0) {
                    v.push((x, y));
                }
            }
        }
        v
    }

    #[test]
    fn rect_with_edges_through_centres_takes_left_and_bottom() {
        // GL rect [2.5, 6.5]² in a 16-high buffer: raster y = 16 − y.
        let h = 16.0;
        let q = [
            wv(2.5, h - 2.5),
            wv(6.5, h - 2.5),
            wv(6.5, h - 6.5),
            wv(2.5, h - 6.5),
        ];
        let mut px = Vec::new();
        for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
            px.extend(covered(
                &setup_tri(
                    &t,
                    [&ONES; 3],
                    None,
                    &Varyings::default(),
                    None,
                    BIG,
                    0,
                    &mut Vec::new(),
                )
                .unwrap(),
            ));
        }
        px.sort();
        let before = px.len();
        px.dedup();
        assert_eq!(before, px.len(), "shared diagonal hit twice");
        // GL x 2..5, y 2..5 → raster rows 16−1−5 ..= 16−1−2 = 10..=13.
        let mut want = Vec::new();
        for y in 10..=13 {
            for x in 2..=5 {
                want.push((x, y));
            }
        }
        want.sort();
        assert_eq!(px, want);
    }

    #[test]
    fn both_windings_cover_the_same_pixels() {
        let a = [wv(1.3, 2.7), wv(20.1, 5.5), wv(9.9, 30.2)];
        let b = [a[0], a[2], a[1]];
        assert_eq!(
            covered(
                &setup_tri(
                    &a,
                    [&ONES; 3],
                    None,
                    &Varyings::default(),
                    None,
                    BIG,
                    0,
                    &mut Vec::new()
                )
                .unwrap()
            ),
            covered(
                &setup_tri(
                    &b,
                    [&ONES; 3],
                    None,
                    &Varyings::default(),
                    None,
                    BIG,
                    0,
                    &mut Vec::new()
                )
                .unwrap()
            )
        );
    }

    #[test]
    fn fan_has_no_gaps_or_double_hits() {
        let c = wv(31.7, 32.2);
        let n = 37;
        let mut hits = std::collections::HashMap::new();
        for i in 0..n {
            let a0 = i as f32 / n as f32 * std::f32::consts::TAU;
            let a1 = (i + 1) as f32 / n as f32 * std::f32::consts::TAU;
            let p0 = wv(31.7 + 25.0 * a0.cos(), 32.2 + 25.0 * a0.sin());
            let p1 = wv(31.7 + 25.0 * a1.cos(), 32.2 + 25.0 * a1.sin());
            if let Some(t) = setup_tri(
                &[c, p0, p1],
                [&ONES[..]; 3],
                None,
                &Varyings::default(),
                None,
                BIG,
                0,
                &mut Vec::new(),
            ) {
                for p in covered(&t) {
                    *hits.entry(p).or_insert(0) += 1;
                }
            }
        }
        assert!(hits.values().all(|&n| n == 1));
        // The disc's interior is covered.
        assert!(hits.contains_key(&(31, 32)) && hits.contains_key(&(40, 40)));
    }
}
