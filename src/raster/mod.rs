//! The tiled rasterizer (DESIGN.md: llvmpipe's lp_setup / lp_scene /
//! lp_rast split). Primitives are set up and binned into per-tile command
//! lists on the calling thread; a full scene goes to the worker threads
//! ([`pool`]), which take whole tiles and run their commands in submission
//! order, so the image is identical whatever the thread count or tile size.

pub(crate) mod copy_out;
mod fast;
pub mod fragment;
pub mod lines;
pub mod points;
pub mod pool;
pub mod setup;
mod small;
pub mod stipple;
pub mod textured;

use std::sync::atomic::AtomicBool;

/// Set by `softgl::set_simd_kernels(false)`: the fill kernel's portable forms
/// run even where AVX2 is present (tests compare the two).
pub(crate) static SIMD_OFF: AtomicBool = AtomicBool::new(false);

use crate::framebuffer::{Framebuffer, Tile};
use crate::math::unorm24;
use fragment::FragState;
use setup::{slot, Aa, Plane, Point, Prim, Quad, Rect, Tri};

/// A glClear restricted to a rectangle (scissor) with its masks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clear {
    pub rect: Rect,
    /// Packed RGBA8 value and byte mask (colour mask), if clearing colour.
    pub color: Option<(u32, u32)>,
    pub depth: Option<u32>,
    /// Value and write mask.
    pub stencil: Option<(u8, u8)>,
}

/// One entry of a tile's command list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cmd {
    Clear(u32),
    Tri(u32),
    Line(u32),
    Point(u32),
}

/// Everything binned since the last flush.
pub struct Scene {
    pub states: Vec<FragState>,
    pub tris: Vec<Tri>,
    /// Antialiasing coverage of smooth lines' and points' triangles
    /// (`Tri::aa`).
    pub aa: Vec<Aa>,
    /// Attribute planes of the triangles (`Tri::planes`).
    pub planes: Vec<Plane>,
    /// Set-up lines (their planes are in `planes` too).
    pub lines: Vec<Quad>,
    pub points: Vec<Point>,
    pub clears: Vec<Clear>,
    pub bins: Vec<Vec<Cmd>>,
    tiles_x: i32,
    tiles_y: i32,
    tile_size: i32,
    /// Commands binned since the last flush (all tiles).
    pub cmd_count: usize,
    /// Set-up primitives after which the scene is full ([`prim_threshold`]).
    pub prim_limit: usize,
}

/// Binned commands after which a scene is flushed to bound its memory.
pub const FLUSH_THRESHOLD: usize = 1 << 20;

/// Set-up primitives after which a scene is flushed, so that the
/// primitives and their planes are still in the cache when the tiles read
/// them back (200k small triangles, 40 MB, spent most of their raster
/// time on cache misses). Read once from `SOFTGL_SCENE_PRIMS` (for
/// measuring); the image does not depend on it.
fn prim_threshold() -> usize {
    static T: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *T.get_or_init(|| {
        std::env::var("SOFTGL_SCENE_PRIMS")
            .ok()
            .and_then(|v| v.parse().ok())
            .filter(|&n| n > 0)
            // 8192 set-up triangles and their planes: about 2 MB.
            .unwrap_or(8192)
    })
}

impl Scene {
    pub fn new(fb: &Framebuffer) -> Self {
        Scene {
            states: Vec::new(),
            tris: Vec::new(),
            aa: Vec::new(),
            planes: Vec::new(),
            lines: Vec::new(),
            points: Vec::new(),
            clears: Vec::new(),
            bins: (0..fb.tiles_x * fb.tiles_y).map(|_| Vec::new()).collect(),
            tiles_x: fb.tiles_x,
            tiles_y: fb.tiles_y,
            tile_size: fb.tile_size,
            cmd_count: 0,
            prim_limit: prim_threshold(),
        }
    }

    /// The scene with its primitive limit `n` (None: the default).
    pub fn with_prim_limit(mut self, n: Option<usize>) -> Self {
        if let Some(n) = n {
            self.prim_limit = n;
        }
        self
    }

    pub fn is_empty(&self) -> bool {
        self.cmd_count == 0
    }

    /// Whether this scene bins for `fb`'s tiles.
    pub fn fits(&self, fb: &Framebuffer) -> bool {
        (self.tiles_x, self.tiles_y, self.tile_size) == (fb.tiles_x, fb.tiles_y, fb.tile_size)
    }

    /// Whether the scene should be flushed now (see [`prim_threshold`]).
    pub fn is_full(&self) -> bool {
        self.cmd_count >= FLUSH_THRESHOLD
            || self.tris.len() + self.lines.len() + self.points.len() >= self.prim_limit
    }

    /// Empties the scene, keeping its allocations.
    pub fn reset(&mut self) {
        self.states.clear();
        self.tris.clear();
        self.aa.clear();
        self.planes.clear();
        self.lines.clear();
        self.points.clear();
        self.clears.clear();
        for b in &mut self.bins {
            b.clear();
        }
        self.cmd_count = 0;
    }

    /// The index of `st` in this scene, adding it if it differs from the last one.
    pub fn state_index(&mut self, st: &FragState) -> u32 {
        if self.states.last() != Some(st) {
            self.states.push(st.clone());
        }
        (self.states.len() - 1) as u32
    }

    /// Bins `cmd` in every tile `r` touches. Inlined into the callers
    /// (the set-up of every small triangle ends here): the one-tile case
    /// is a few instructions, the loop over several tiles out of line.
    #[inline(always)]
    fn bin_rect(&mut self, r: &Rect, cmd: Cmd) {
        let ts = self.tile_size;
        // The tile size is a power of two: a shift instead of a division
        // for the (usual) non-negative coordinates, where both agree.
        let sh = ts.trailing_zeros();
        let tile = |v: i32| if v >= 0 { v >> sh } else { v / ts };
        let tx0 = tile(r.x0).max(0);
        let ty0 = tile(r.y0).max(0);
        let tx1 = tile(r.x1 - 1).min(self.tiles_x - 1);
        let ty1 = tile(r.y1 - 1).min(self.tiles_y - 1);
        if tx0 == tx1 && ty0 == ty1 {
            // One tile, the usual case of small primitives.
            self.bins[(ty0 * self.tiles_x + tx0) as usize].push(cmd);
            self.cmd_count += 1;
            return;
        }
        self.bin_tiles([tx0, ty0, tx1, ty1], cmd);
    }

    /// [`Self::bin_rect`] over the tiles `tx0..=tx1` × `ty0..=ty1`.
    #[inline(never)]
    fn bin_tiles(&mut self, [tx0, ty0, tx1, ty1]: [i32; 4], cmd: Cmd) {
        for ty in ty0..=ty1 {
            for tx in tx0..=tx1 {
                self.bins[(ty * self.tiles_x + tx) as usize].push(cmd);
                self.cmd_count += 1;
            }
        }
    }

    #[inline(always)]
    pub fn add_tri(&mut self, t: Tri) {
        let idx = self.tris.len() as u32;
        let bb = t.bbox;
        self.tris.push(t);
        self.bin_rect(&bb, Cmd::Tri(idx));
    }

    /// [`Self::add_tri`] of a triangle with antialiasing coverage `aa`.
    pub fn add_tri_aa(&mut self, mut t: Tri, aa: Aa) {
        t.aa = self.aa.len() as u32;
        self.aa.push(aa);
        self.add_tri(t);
    }

    /// The antialiasing coverage of `p`, if it has one.
    #[inline]
    pub fn aa_of<const E: usize>(&self, p: &Prim<E>) -> Option<&Aa> {
        if p.aa == setup::NO_AA {
            None
        } else {
            self.aa.get(p.aa as usize)
        }
    }

    pub fn add_quad(&mut self, q: Quad) {
        let idx = self.lines.len() as u32;
        let bb = q.bbox;
        self.lines.push(q);
        self.bin_rect(&bb, Cmd::Line(idx));
    }

    pub fn add_point(&mut self, p: Point) {
        let idx = self.points.len() as u32;
        let r = p.rect;
        self.points.push(p);
        self.bin_rect(&r, Cmd::Point(idx));
    }

    pub fn add_clear(&mut self, c: Clear) {
        if c.rect.is_empty() {
            return;
        }
        let idx = self.clears.len() as u32;
        let r = c.rect;
        self.clears.push(c);
        self.bin_rect(&r, Cmd::Clear(idx));
    }
}

/// Runs one tile's commands (`fma`: [`crate::cpu::has_fma`]).
pub(crate) fn run_bin(scene: &Scene, tile: &mut Tile, bin: &[Cmd], fma: bool) {
    if fma {
        // SAFETY: the CPU has FMA, SSE4.1 and AVX2 (`fma` is the run-time check).
        unsafe { run_tile_fma(scene, tile, bin) }
    } else {
        run_tile(scene, tile, bin)
    }
}

/// [`run_tile`] compiled with hardware FMA and SSE4.1 rounding, which the
/// plane evaluation (`mul_add`) and the conversions (`round_ties_even`)
/// need to be fast; results are identical either way.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma,sse4.1,avx2")]
unsafe fn run_tile_fma(scene: &Scene, tile: &mut Tile, bin: &[Cmd]) {
    run_tile(scene, tile, bin)
}

#[cfg(not(target_arch = "x86_64"))]
unsafe fn run_tile_fma(scene: &Scene, tile: &mut Tile, bin: &[Cmd]) {
    run_tile(scene, tile, bin)
}

/// How many commands ahead [`run_tile`] prefetches a triangle, and (half
/// as far) its planes.
const PREFETCH: usize = 4;

/// Prefetches the cache lines of `p`'s first `len` bytes (`len` at most
/// 129, so that three lines cover them).
#[inline(always)]
fn prefetch<T>(p: &T, len: usize) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        let p = p as *const T as *const i8;
        // SAFETY: a prefetch is only a hint: it reads nothing
        // architecturally and cannot fault.
        unsafe {
            _mm_prefetch::<_MM_HINT_T0>(p);
            _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(len / 2));
            _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(len - 1));
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (p, len);
}

#[inline(always)]
fn run_tile(scene: &Scene, tile: &mut Tile, bin: &[Cmd]) {
    // Whether the untextured fast kernel takes the triangles of the state
    // with this index (`fast::fits`), and the small-triangle path
    // (`small::takes`), kept while the state stays the same:
    // the checks, once per state rather than per triangle and tile.
    let mut fits: Option<(u32, bool, bool)> = None;
    for (k, cmd) in bin.iter().enumerate() {
        // A tile's triangles are scattered over the scene (each is binned
        // where it lies): many small ones spend more time waiting for
        // their set-up data than rasterizing. Ask for it a few commands
        // ahead: the triangle, then (once it has arrived) its planes.
        if let Some(&Cmd::Tri(j)) = bin.get(k + PREFETCH) {
            if let Some(t) = scene.tris.get(j as usize) {
                prefetch(t, std::mem::size_of::<Tri>());
            }
        }
        if let Some(&Cmd::Tri(j)) = bin.get(k + PREFETCH / 2) {
            if let Some(pl) = scene
                .tris
                .get(j as usize)
                .and_then(|t| scene.planes.get(t.planes as usize))
            {
                prefetch(pl, 4 * std::mem::size_of::<Plane>());
            }
        }
        if !matches!(cmd, Cmd::Clear(_)) {
            // Drawing reads and writes the buffers: a pending clear is
            // stored first.
            tile.materialize();
        }
        match *cmd {
            Cmd::Clear(i) => clear_tile(&scene.clears[i as usize], tile),
            Cmd::Tri(i) => {
                let t = &scene.tris[i as usize];
                let st = &scene.states[t.state as usize];
                let planes = &scene.planes[t.planes as usize..][..st.varyings.count()];
                let aa = scene.aa_of(t);
                let (fast, small) = match fits {
                    Some((s, f, sm)) if s == t.state => (f, sm),
                    _ => {
                        let f = fast::fits(st);
                        let sm = f && small::takes(st, tile);
                        fits = Some((t.state, f, sm));
                        (f, sm)
                    }
                };
                if fast && aa.is_none() {
                    // What `raster_tri` would do, without its checks.
                    let r = t.bbox.intersect(&tile_rect(tile));
                    if !r.is_empty() {
                        let done = small && small::raster_tri(t, planes, st, tile, r, t.flat);
                        if !done {
                            fast::raster_tri(t, planes, st, tile, r, t.flat);
                        }
                    }
                    continue;
                }
                raster_tri(t, aa, planes, st, tile)
            }
            Cmd::Line(i) => {
                let q = &scene.lines[i as usize];
                let st = &scene.states[q.state as usize];
                let planes = &scene.planes[q.planes as usize..][..st.varyings.count()];
                raster_tri(q, scene.aa_of(q), planes, st, tile)
            }
            Cmd::Point(i) => {
                let p = &scene.points[i as usize];
                let st = &scene.states[p.state as usize];
                let r = p.rect.intersect(&tile_rect(tile));
                if r.is_empty() {
                    continue;
                }
                let (tx0, ty0, tw) = (tile.x0, tile.y0, tile.w);
                let Tile {
                    color,
                    depth,
                    stencil,
                    ..
                } = tile;
                let a = &p.attrs;
                let rgba = match textured::TexShader::new(st, false) {
                    Some(sh) => sh.shade_attrs(a, a),
                    None => st.shade_color(|k| a[k], a[slot::FOG]),
                };
                let z = unorm24(p.z);
                for y in r.y0..r.y1 {
                    for x in r.x0..r.x1 {
                        let idx = ((y - ty0) * tw + (x - tx0)) as usize;
                        st.apply(color, depth, stencil, idx, z, rgba);
                    }
                }
            }
        }
    }
}

fn tile_rect(tile: &Tile) -> Rect {
    Rect {
        x0: tile.x0,
        y0: tile.y0,
        x1: tile.x0 + tile.w,
        y1: tile.y0 + tile.h,
    }
}

// Inlined into `run_tile`, so that under `run_tile_fma` the fills are
// compiled as AVX2 stores (twice the width of the baseline's).
#[inline(always)]
fn clear_tile(c: &Clear, tile: &mut Tile) {
    let r = c.rect.intersect(&tile_rect(tile));
    if r.is_empty() {
        return;
    }
    if r == tile_rect(tile) {
        // The usual glClear, of whole buffers: left pending where the
        // result is one value per buffer (`Pending`).
        clear_whole(c, tile);
        return;
    }
    tile.materialize();
    for y in r.y0..r.y1 {
        let i0 = tile.index(r.x0, y);
        clear_span(c, tile, i0..i0 + (r.x1 - r.x0) as usize);
    }
}

/// [`clear_tile`] of the whole tile. A buffer whose every pixel holds one
/// value afterwards (an unmasked clear, or a masked one of a pending
/// clear: the masked combination of two uniform values) is only recorded
/// as pending; the others are filled now, as before.
#[inline(always)]
fn clear_whole(c: &Clear, tile: &mut Tile) {
    let p = &mut tile.pending;
    if let Some((v, m)) = c.color {
        match p.color {
            Some(old) => p.color = Some((v & m) | (old & !m)),
            None if m == !0 => p.color = Some(v),
            None => {
                for px in &mut tile.color {
                    *px = (v & m) | (*px & !m);
                }
            }
        }
    }
    if let (Some(z), false) = (c.depth, tile.depth.is_empty()) {
        p.depth = Some(z);
    }
    if let (Some((s, m)), false) = (c.stencil, tile.stencil.is_empty()) {
        match p.stencil {
            Some(old) => p.stencil = Some((s & m) | (old & !m)),
            None if m == !0 => p.stencil = Some(s),
            None => {
                for px in &mut tile.stencil {
                    *px = (s & m) | (*px & !m);
                }
            }
        }
    }
}

/// Clears the pixels `span` of the tile (index range) under `c`'s masks.
#[inline(always)]
fn clear_span(c: &Clear, tile: &mut Tile, span: std::ops::Range<usize>) {
    if let Some((v, m)) = c.color {
        let px = &mut tile.color[span.clone()];
        if m == !0 {
            px.fill(v);
        } else {
            px.iter_mut().for_each(|p| *p = (v & m) | (*p & !m));
        }
    }
    if let (Some(z), false) = (c.depth, tile.depth.is_empty()) {
        tile.depth[span.clone()].fill(z);
    }
    if let (Some((s, m)), false) = (c.stencil, tile.stencil.is_empty()) {
        for p in &mut tile.stencil[span] {
            *p = (s & m) | (*p & !m);
        }
    }
}

/// Pixels shaded together: the plane arithmetic of a block runs as one
/// 8-lane vector loop (the per-lane arithmetic, and so the image, is the
/// same as one pixel at a time).
const BLOCK: usize = 8;

/// `unorm8` without branches (same results, NaN → 0), so blocks vectorize.
// `clamp` would keep NaN (and to_int_unchecked needs a number): max/min on purpose.
#[allow(clippy::manual_clamp)]
#[inline(always)]
fn unorm8_v(c: f32) -> u32 {
    let v = (c.max(0.0).min(1.0) * 255.0).round_ties_even();
    // SAFETY: max/min map NaN to 0 and clamp, so v is an integer in 0..=255,
    // representable in i32 (the checked `as` cast would not vectorize).
    unsafe { v.to_int_unchecked::<i32>() as u32 }
}

/// `unorm24` without branches (same results, NaN → 0).
#[allow(clippy::manual_clamp)]
#[inline(always)]
fn unorm24_v(z: f32) -> u32 {
    let v = (z.max(0.0).min(1.0) * 16_777_215.0).round_ties_even();
    // SAFETY: as in `unorm8_v`: v is an integer in 0..=16777215.
    unsafe { v.to_int_unchecked::<i32>() as u32 }
}

// Lane loops index several per-lane arrays at once.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn raster_tri<const E: usize>(
    t: &Prim<E>,
    aa: Option<&Aa>,
    p: &[Plane],
    st: &FragState,
    tile: &mut Tile,
) {
    let r = t.bbox.intersect(&tile_rect(tile));
    if r.is_empty() {
        return;
    }
    // Triangles only (lines keep the row cut below).
    let fast_tri = (t as &dyn std::any::Any)
        .downcast_ref::<setup::Tri>()
        .filter(|_| aa.is_none() && fast::fits_ops(st));
    // Untextured first: no texture shader to build (most small triangles;
    // `run_tile` sends them to `fast_tri` without this function).
    if let (Some(t3), true) = (fast_tri, fast::fits(st)) {
        return fast::raster_tri(t3, p, st, tile, r, t.flat);
    }
    let tex = textured::TexShader::new(st, t.flat);
    if let (Some(t3), Some(Some(f))) = (fast_tri, tex.as_ref().map(|sh| sh.fast())) {
        return fast::raster_tri_tex(t3, p, st, tile, r, f);
    }
    // Flat colour planes are constants: convert once.
    let flat = t.flat.then(|| {
        let mut a = [0.0f32; setup::NV];
        for k in 0..st.varyings.color_planes() {
            a[k] = p[k].a0;
        }
        setup::flat_rgba(&a, st.varyings.color_sum)
    });
    let edges = t.edges;
    let Tile {
        color,
        depth,
        stencil,
        ..
    } = tile;
    let (tx0, ty0, tw) = (tile.x0, tile.y0, tile.w);
    let lanes: [f32; BLOCK] = std::array::from_fn(|l| l as f32);
    for y in r.y0..r.y1 {
        let mut ev: [i64; E] = std::array::from_fn(|i| edges[i].eval(r.x0, y));
        let fy = y as f32;
        let row = ((y - ty0) * tw - tx0) as isize;
        let mut x = r.x0;
        let mut x_end = r.x1;
        if E == 4 {
            // Lines: a long thin quad covers little of its bounding box, so
            // the row is cut to the span inside every edge first (whole
            // blocks from r.x0, so that the lanes, and the 2×2 quads of the
            // texture LOD, stay where they would be).
            let (mut lo, mut hi) = (r.x0 as i64, r.x1 as i64 - 1);
            for i in 0..E {
                let (a, v) = (edges[i].a, ev[i]);
                let x0 = r.x0 as i64;
                if a > 0 {
                    lo = lo.max(x0 + (-v).div_euclid(a) + ((-v).rem_euclid(a) != 0) as i64);
                } else if a < 0 {
                    hi = hi.min(x0 + v.div_euclid(-a));
                } else if v < 0 {
                    hi = lo - 1;
                }
            }
            if lo > hi {
                continue;
            }
            let skip = (lo - r.x0 as i64) / BLOCK as i64 * BLOCK as i64;
            x += skip as i32;
            for i in 0..E {
                ev[i] += edges[i].a * skip;
            }
            x_end = (hi + 1) as i32;
        }
        while x < x_end {
            let n = ((r.x1 - x) as usize).min(BLOCK);
            // Coverage of the block's pixels.
            let mut mask = 0u32;
            for l in 0..n {
                let l64 = l as i64;
                // Inside all edges iff no edge value is negative.
                let or = (0..E).fold(0i64, |acc, i| acc | (ev[i] + edges[i].a * l64));
                if or >= 0 {
                    mask |= 1 << l;
                }
            }
            // The polygon stipple masks polygons only (§3.5.2): not line
            // quads, nor the triangles of smooth lines and points.
            if let (Some(s), 3, None) = (&st.stipple, E, aa) {
                mask &= s.bits(x, y);
            }
            let step = BLOCK as i64;
            for i in 0..E {
                ev[i] += edges[i].a * step;
            }
            if mask == 0 {
                x += BLOCK as i32;
                continue;
            }
            let fx: [f32; BLOCK] = std::array::from_fn(|l| x as f32 + lanes[l]);
            // Smooth lines and points: the alpha factor per lane; a point
            // fragment outside its disc is discarded before any test.
            let mut cov = [1.0f32; BLOCK];
            if let Some(aa) = aa {
                for l in 0..n {
                    if mask & (1 << l) != 0 {
                        match aa.coverage(fx[l], fy, 1.0f32 / t.oow.eval(fx[l], fy)) {
                            Some(c) => cov[l] = c,
                            None => mask &= !(1 << l),
                        }
                    }
                }
                if mask == 0 {
                    x += BLOCK as i32;
                    continue;
                }
            }
            let aa_on = aa.is_some();
            let fin = |rgba: [u8; 4], l: usize| {
                if aa_on {
                    setup::apply_coverage(rgba, cov[l])
                } else {
                    rgba
                }
            };
            let i0 = (row + x as isize) as usize;
            // Depth first: a failing fragment needs no colour.
            let mut z = [0u32; BLOCK];
            for l in 0..BLOCK {
                z[l] = unorm24_v(t.z.eval(fx[l], fy));
            }
            // With the alpha test on, depth waits for the colour (§4.1
            // order: alpha test before the depth test and its write).
            if st.alpha_test.is_none() {
                if st.stencil.is_none() {
                    if st.depth_test {
                        for l in 0..n {
                            if mask & (1 << l) != 0 && !st.depth_only_pass(depth, i0 + l, z[l]) {
                                mask &= !(1 << l);
                            }
                        }
                    }
                } else {
                    for l in 0..n {
                        if mask & (1 << l) != 0 && !st.depth_pass(depth, stencil, i0 + l, z[l]) {
                            mask &= !(1 << l);
                        }
                    }
                }
            }
            if mask != 0 {
                if tex.is_none() && (st.fog.is_some() || aa_on) {
                    // Fogged or antialiased, untextured: colour (and
                    // secondary) in float, fog per fragment, the coverage
                    // times alpha, then convert.
                    let fp = p[st.varyings.fog_plane().unwrap_or(0)];
                    for l in 0..n {
                        if mask & (1 << l) == 0 {
                            continue;
                        }
                        let w = 1.0f32 / t.oow.eval(fx[l], fy);
                        let a = |k: usize| {
                            let v = if t.flat {
                                p[k].a0
                            } else {
                                p[k].eval(fx[l], fy) * w
                            };
                            if k == 3 {
                                v * cov[l]
                            } else {
                                v
                            }
                        };
                        let c = st.shade_color(a, fp.eval(fx[l], fy) * w);
                        st.finish(color, depth, stencil, i0 + l, z[l], c);
                    }
                } else if let Some(sh) = &tex {
                    let mut rgba = [[0u8; 4]; BLOCK];
                    sh.shade_block(p, &t.oow, x, y, mask, &mut rgba);
                    for l in 0..n {
                        if mask & (1 << l) != 0 {
                            st.finish(color, depth, stencil, i0 + l, z[l], fin(rgba[l], l));
                        }
                    }
                } else if let Some(c) = flat {
                    for l in 0..n {
                        if mask & (1 << l) != 0 {
                            st.finish(color, depth, stencil, i0 + l, z[l], fin(c, l));
                        }
                    }
                } else {
                    {
                        let mut c = [[0u32; BLOCK]; 4];
                        if st.varyings.color_sum {
                            // Primary + secondary, each interpolated, summed in float.
                            for l in 0..BLOCK {
                                let w = 1.0f32 / t.oow.eval(fx[l], fy);
                                for k in 0..3 {
                                    let s = p[slot::SECONDARY + k].eval(fx[l], fy) * w;
                                    c[k][l] = unorm8_v(p[k].eval(fx[l], fy) * w + s);
                                }
                                c[3][l] = unorm8_v(p[3].eval(fx[l], fy) * w);
                            }
                        } else {
                            for l in 0..BLOCK {
                                let w = 1.0f32 / t.oow.eval(fx[l], fy);
                                for k in 0..4 {
                                    c[k][l] = unorm8_v(p[k].eval(fx[l], fy) * w);
                                }
                            }
                        }
                        for l in 0..n {
                            if mask & (1 << l) != 0 {
                                let rgba =
                                    [c[0][l] as u8, c[1][l] as u8, c[2][l] as u8, c[3][l] as u8];
                                st.finish(color, depth, stencil, i0 + l, z[l], fin(rgba, l));
                            }
                        }
                    }
                }
            }
            x += BLOCK as i32;
        }
    }
}
