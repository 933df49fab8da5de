//! The GL context: all state, the framebuffer, the binned scene, and the
//! plumbing every command shares (errors, begin/end, derived state, flush).
//! The commands themselves live in `api/`, one file per area of the spec.

use crate::buffer::{BufferNamespace, SharedBuffers};
use crate::dlist::{ListState, Lists, SharedLists};
use crate::enums::Primitive;
use crate::error::{Error, GlResult};
use crate::framebuffer::{pack_rgba, Framebuffer};
use crate::light::{Lighter, LitColor, MaterialRun};
use crate::prim::PrimState;
use crate::raster::fragment::FragState;
use crate::raster::setup::Rect;
use crate::raster::{self, Scene};
use crate::state::State;
use crate::texture::namespace::{Namespace, SharedNamespace};
use crate::texture::object::{TexObject, TexTarget};
use crate::tnl::{ClipVert, Vertex};
use std::sync::Arc;

/// Largest framebuffer side a context accepts (GL_MAX_VIEWPORT_DIMS).
pub const MAX_SIZE: i32 = crate::state::MAX_VIEWPORT_DIM;

/// Vertices per chunk when a batch of independent primitives is
/// transformed and assembled piecewise (a multiple of 2 and 3, so chunks
/// hold whole points, lines and triangles): about 200 KB of transformed
/// vertices, window positions and clip masks, which stay in the L2 cache.
/// glDrawArrays gathers such batches in chunks of this size too.
pub(crate) const CHUNK_VERTS: usize = 3072;

/// The objects several contexts can share (OSMesa's share list, GL 1.5
/// §3.8.12, §5.4 and §2.9): texture objects, display lists and buffer
/// objects, before or after the contexts exist.
#[derive(Clone)]
pub struct ShareGroup {
    textures: SharedNamespace,
    lists: SharedLists,
    buffers: SharedBuffers,
}

impl ShareGroup {
    pub fn new() -> Self {
        ShareGroup {
            textures: Namespace::new_shared(),
            lists: Lists::new_shared(),
            buffers: BufferNamespace::new_shared(),
        }
    }
}

impl std::fmt::Debug for ShareGroup {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ShareGroup")
    }
}

impl Default for ShareGroup {
    fn default() -> Self {
        Self::new()
    }
}

/// `fb` with every alpha set to 1 when the colour buffer has no alpha
/// bits. Such a buffer then reads alpha 1 everywhere, as GL 1.5 §4.3.2
/// and §4.1.8 say (and the blend factors DST_ALPHA are 1), because no
/// write changes it: [`Context::frag_state`] leaves alpha out of every
/// colour mask.
fn opaque(fb: Framebuffer, alpha_bits: u32) -> Framebuffer {
    if alpha_bits == 0 {
        for t in &fb.tiles {
            t.lock().color.fill(pack_rgba([0, 0, 0, 255]));
        }
    }
    fb
}

/// Configuration of a context's buffers and rasterizer.
#[derive(Clone, Debug)]
pub struct ContextBuilder {
    width: i32,
    height: i32,
    depth_bits: u32,
    stencil_bits: u32,
    accum_bits: u32,
    alpha_bits: u32,
    threads: Option<usize>,
    tile_size: i32,
    scene_prims: Option<usize>,
    share: Option<ShareGroup>,
}

impl ContextBuilder {
    /// Shares texture objects and display lists with `other`
    /// (OSMesaCreateContextExt's `sharelist`): names and objects are common
    /// to both (GL 1.5 §3.8.12, §5.4).
    pub fn share_with(mut self, other: &Context) -> Self {
        self.share = Some(other.share_group());
        self
    }

    /// Uses `group`'s texture objects and display lists, shared with every
    /// context using it.
    pub fn share_group(mut self, group: &ShareGroup) -> Self {
        self.share = Some(group.clone());
        self
    }

    /// Depth buffer bits: 0 for none; 16, 24 and 32 all give the 24-bit
    /// buffer Mesa's llvmpipe gives (FINDINGS §3.1).
    pub fn depth_bits(mut self, bits: u32) -> Self {
        self.depth_bits = bits;
        self
    }
    /// Stencil bits: 0 or 8.
    pub fn stencil_bits(mut self, bits: u32) -> Self {
        self.stencil_bits = bits;
        self
    }
    /// Accumulation buffer bits per channel: 0 for none; any other value
    /// gives the 16-bit signed buffer Mesa's OSMesa gives.
    pub fn accum_bits(mut self, bits: u32) -> Self {
        self.accum_bits = bits;
        self
    }
    /// Alpha bits of the colour buffer: 8 (the default), or 0 for a buffer
    /// without alpha, as OSMesa's OSMESA_RGB, OSMESA_BGR and OSMESA_RGB_565
    /// buffers are: the destination alpha is then 1 wherever it is read
    /// (blending, glReadPixels, glCopyPixels, glAccum; GL 1.5 §4.1.8,
    /// §4.3.2) and GL_ALPHA_BITS is 0.
    pub fn alpha_bits(mut self, bits: u32) -> Self {
        self.alpha_bits = if bits > 0 { 8 } else { 0 };
        self
    }
    /// Rasterizer threads (default: `SOFTGL_THREADS`, else all cores).
    pub fn threads(mut self, n: usize) -> Self {
        self.threads = Some(n.max(1));
        self
    }
    /// Tile side in pixels, a power of two in 8..=256 (default 64). The
    /// image does not depend on it.
    pub fn tile_size(mut self, n: u32) -> Self {
        self.tile_size = n.clamp(8, 256).next_power_of_two() as i32;
        self
    }
    /// Set-up primitives after which a scene is rasterized even inside a
    /// batch (default: `SOFTGL_SCENE_PRIMS`, else 8192). The image does
    /// not depend on it; for measuring and tests.
    #[doc(hidden)]
    pub fn scene_prims(mut self, n: usize) -> Self {
        self.scene_prims = Some(n.max(1));
        self
    }
    /// Creates the context; `Err(InvalidValue)` for a size outside
    /// 1..=16384, `Err(OutOfMemory)` if the buffers cannot be allocated.
    pub fn build(self) -> GlResult<Context> {
        if !(1..=MAX_SIZE).contains(&self.width) || !(1..=MAX_SIZE).contains(&self.height) {
            return Err(Error::InvalidValue);
        }
        let depth_bits = if self.depth_bits > 0 { 24 } else { 0 };
        let stencil_bits = if self.stencil_bits > 0 { 8 } else { 0 };
        let fb = Framebuffer::new(
            self.width,
            self.height,
            self.tile_size,
            depth_bits,
            stencil_bits,
        )?;
        let threads = self.threads.unwrap_or_else(default_threads);
        let accum = crate::api::AccumBuffer::new(self.width, self.height, self.accum_bits)?;
        let share = self.share.unwrap_or_default();
        Ok(Context {
            st: State::new(self.width, self.height),
            error: None,
            scene: Scene::new(&fb).with_prim_limit(self.scene_prims),
            fb: std::sync::Arc::new(opaque(fb, self.alpha_bits)),
            pool: raster::pool::Pool::new(threads),
            accum_bits: self.accum_bits,
            alpha_bits: self.alpha_bits,
            accum,
            begin: None,
            vert_room: 0,
            stream_verts: false,
            verts: Vec::new(),
            mat_runs: Vec::new(),
            tex_capture: 0,
            fog_capture: false,
            fog_verts: Vec::new(),
            sec_capture: false,
            sec_verts: Vec::new(),
            arrays: Default::default(),
            batch: Default::default(),
            edge_flag_capture: false,
            edge_flag_verts: Vec::new(),
            tex_verts: Default::default(),
            clip_verts: Vec::new(),
            clip_verts_untextured: Vec::new(),
            lit_front: Vec::new(),
            lit_back: Vec::new(),
            light_scratch: Default::default(),
            asm_buffers: Default::default(),
            tex_ns: share.textures,
            buf_ns: share.buffers,
            dl: ListState::new(share.lists),
            drawing_elements: false,
            attrib: Default::default(),
            tex_defaults: TexTarget::ALL.map(|t| Arc::new(TexObject::new(t))),
            tex_proxies: TexTarget::ALL.map(TexObject::new),
            queries: Default::default(),
            modes: Default::default(),
        })
    }
}

fn default_threads() -> usize {
    if let Some(n) = std::env::var("SOFTGL_THREADS")
        .ok()
        .and_then(|s| s.trim().parse::<usize>().ok())
    {
        return n.clamp(1, 256);
    }
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

/// A GL 1.5 rendering context with its own framebuffer.
///
/// ```
/// use softgl::{Context, Primitive};
/// let mut gl = Context::builder(64, 64).depth_bits(24).build().unwrap();
/// gl.clear_color(0.0, 0.0, 0.0, 1.0);
/// gl.clear(softgl::gl::GL_COLOR_BUFFER_BIT).unwrap();
/// gl.begin(Primitive::Triangles).unwrap();
/// gl.color(1.0, 0.0, 0.0, 1.0);
/// gl.vertex(-1.0, -1.0, 0.0, 1.0);
/// gl.vertex(1.0, -1.0, 0.0, 1.0);
/// gl.vertex(0.0, 1.0, 0.0, 1.0);
/// gl.end().unwrap();
/// let img = gl.read_image();
/// assert_eq!(img.get_pixel(32, 40).0, [255, 0, 0, 255]);
/// ```
pub struct Context {
    pub(crate) st: State,
    pub(crate) error: Option<Error>,
    /// Shared with the rasterizer's workers while a scene is in flight.
    pub(crate) fb: std::sync::Arc<Framebuffer>,
    /// The scene being binned.
    pub(crate) scene: Scene,
    /// The worker threads and the scene they rasterize.
    pub(crate) pool: raster::pool::Pool,
    pub(crate) accum_bits: u32,
    /// Alpha bits of the colour buffer (8, or 0: [`ContextBuilder::alpha_bits`]).
    pub(crate) alpha_bits: u32,
    /// The accumulation buffer (§4.2.4), empty without one.
    pub(crate) accum: crate::api::AccumBuffer,
    /// The open glBegin, if any.
    pub(crate) begin: Option<Primitive>,
    pub(crate) verts: Vec<Vertex>,
    /// While a glBegin is open: how many vertices glVertex's fast path
    /// may hold in `verts` (0 when it must not run; set at glBegin, see
    /// `update_vert_room`).
    pub(crate) vert_room: usize,
    /// This glBegin's vertices are drawn a chunk ([`CHUNK_VERTS`]) at a
    /// time as they arrive, instead of all at glEnd: independent
    /// primitives, unlit, with nothing recorded beside position and
    /// colour — the batches `draw_indexed` draws chunk by chunk anyway,
    /// so the primitives and their order are the same, and the vertices
    /// stay in the cache instead of streaming through memory (200k
    /// triangles: 26 MB written and read back).
    pub(crate) stream_verts: bool,
    /// Materials set between glBegin and glEnd, by first vertex.
    pub(crate) mat_runs: Vec<MaterialRun>,
    /// Units whose texture coordinates glVertex records (textured units),
    /// and the coordinates recorded, per unit.
    pub(crate) tex_capture: u8,
    /// Fog coordinates recorded per vertex (fog from GL_FOG_COORD).
    pub(crate) fog_capture: bool,
    pub(crate) fog_verts: Vec<f32>,
    /// Secondary colours recorded per vertex (GL_COLOR_SUM without lighting).
    pub(crate) sec_capture: bool,
    pub(crate) sec_verts: Vec<[f32; 3]>,
    /// Vertex array client state and buffer bindings (§2.8–2.9).
    pub(crate) arrays: crate::array::ClientArrays,
    /// Buffer objects, shared with the contexts of a share list.
    pub(crate) buf_ns: SharedBuffers,
    /// Scratch batch of array draws.
    pub(crate) batch: crate::array::Batch,
    /// Edge flags recorded per vertex (§2.6.2), parallel to `verts`, while
    /// a polygon mode is LINE or POINT (they matter nowhere else).
    pub(crate) edge_flag_capture: bool,
    pub(crate) edge_flag_verts: Vec<bool>,
    pub(crate) tex_verts: [Vec<[f32; 4]>; crate::texture::MAX_UNITS],
    clip_verts: Vec<ClipVert>,
    clip_verts_untextured: Vec<ClipVert<{ crate::raster::setup::slot::TEX }>>,
    lit_front: Vec<LitColor>,
    lit_back: Vec<LitColor>,
    /// Working arrays of lighting and assembly, reused batch to batch.
    light_scratch: crate::light::LightScratch,
    asm_buffers: crate::prim::AsmBuffers,
    /// Texture objects, shared with the contexts of a share list.
    pub(crate) tex_ns: SharedNamespace,
    /// Display lists: the shared namespace and the list being built.
    pub(crate) dl: ListState,
    /// A glDrawElements-family draw is under way (see
    /// `PrimState::quads_as_triangles`).
    pub(crate) drawing_elements: bool,
    /// glPushAttrib / glPushClientAttrib stacks.
    pub(crate) attrib: crate::api::attrib::AttribStacks,
    /// The default textures (name 0) of each target; never shared.
    pub(crate) tex_defaults: [Arc<TexObject>; 4],
    /// The proxy textures of each target (sizes only, §3.8.11).
    pub(crate) tex_proxies: [TexObject; 4],
    /// Occlusion query objects (GL 1.5 §4.1.7).
    pub(crate) queries: crate::query::Queries,
    /// glRenderMode, selection and feedback state (§5.2, §5.3).
    pub(crate) modes: crate::feedback::RenderModes,
}

impl Context {
    /// Starts configuring a context whose framebuffer is `width × height`.
    pub fn builder(width: u32, height: u32) -> ContextBuilder {
        ContextBuilder {
            width: width.min(i32::MAX as u32) as i32,
            height: height.min(i32::MAX as u32) as i32,
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 0,
            alpha_bits: 8,
            threads: None,
            tile_size: 64,
            scene_prims: None,
            share: None,
        }
    }

    /// Framebuffer width in pixels.
    pub fn width(&self) -> u32 {
        self.fb.width as u32
    }

    /// Framebuffer height in pixels.
    pub fn height(&self) -> u32 {
        self.fb.height as u32
    }

    /// The objects this context shares (to share them with another).
    pub fn share_group(&self) -> ShareGroup {
        ShareGroup {
            textures: self.tex_ns.clone(),
            lists: self.dl.ns.clone(),
            buffers: self.buf_ns.clone(),
        }
    }

    /// Rasterizer threads in use.
    pub fn threads(&self) -> usize {
        self.pool.threads()
    }

    /// Depth bits of the framebuffer (0 or 24).
    pub fn depth_bits(&self) -> u32 {
        self.fb.depth_bits
    }

    /// Stencil bits of the framebuffer (0 or 8).
    pub fn stencil_bits(&self) -> u32 {
        self.fb.stencil_bits
    }

    /// Alpha bits of the colour buffer (0 or 8).
    pub fn alpha_bits(&self) -> u32 {
        self.alpha_bits
    }

    /// Accumulation bits per channel of the buffer (0 or 16).
    pub fn accum_bits(&self) -> u32 {
        self.accum.bits()
    }

    /// Records `e` in the sticky error flag unless an error is already
    /// pending (GL 1.5 §2.5).
    pub fn record_error(&mut self, e: Error) {
        if self.error.is_none() {
            self.error = Some(e);
        }
    }

    /// glGetError: returns and clears the pending error.
    pub fn get_error(&mut self) -> Option<Error> {
        self.error.take()
    }

    /// True between glBegin and glEnd.
    pub fn in_begin_end(&self) -> bool {
        self.begin.is_some()
    }

    /// Most commands are illegal between glBegin and glEnd (GL 1.5 §2.6.3).
    #[inline]
    pub(crate) fn outside_begin_end(&self) -> GlResult {
        if self.begin.is_some() {
            Err(Error::InvalidOperation)
        } else {
            Ok(())
        }
    }

    /// Resizes the framebuffer (OSMesaMakeCurrent with a new buffer size).
    /// Pending drawing is finished first; contents are not kept.
    pub fn resize(&mut self, width: u32, height: u32) -> GlResult {
        let (w, h) = (width as i32, height as i32);
        if !(1..=MAX_SIZE).contains(&w) || !(1..=MAX_SIZE).contains(&h) {
            return Err(Error::InvalidValue);
        }
        if w == self.fb.width && h == self.fb.height {
            return Ok(());
        }
        self.flush_scene();
        let fb = Framebuffer::new(
            w,
            h,
            self.fb.tile_size,
            self.fb.depth_bits,
            self.fb.stencil_bits,
        )?;
        let accum = crate::api::AccumBuffer::new(w, h, self.accum_bits)?;
        let limit = self.scene.prim_limit;
        self.scene = Scene::new(&fb).with_prim_limit(Some(limit));
        self.fb = std::sync::Arc::new(opaque(fb, self.alpha_bits));
        self.accum = accum;
        Ok(())
    }

    /// Rasterizes everything binned so far and waits until it is in the
    /// framebuffer: every reader and writer of the buffers outside the
    /// rasterizer calls this first.
    pub(crate) fn flush_scene(&mut self) {
        self.pool.submit(&mut self.scene, &self.fb);
        self.pool.wait();
    }

    /// Starts rasterizing the scene when it has grown large (bounding its
    /// memory) or the workers are idle, and goes on binning into an empty
    /// one meanwhile.
    pub(crate) fn maybe_flush(&mut self) {
        self.pool.submit_if_due(&mut self.scene, &self.fb);
    }

    /// The pixel rectangle drawing may touch: framebuffer ∩ scissor (raster
    /// coordinates). `viewport` also intersects the viewport rectangle.
    pub(crate) fn draw_rect(&self, viewport: bool) -> Rect {
        let fb = Rect {
            x0: 0,
            y0: 0,
            x1: self.fb.width,
            y1: self.fb.height,
        };
        let h = self.fb.height;
        let gl_rect = |x: i32, y: i32, w: i32, hh: i32| Rect {
            x0: x,
            x1: x.saturating_add(w),
            y0: h - y.saturating_add(hh),
            y1: h - y,
        };
        let mut r = fb;
        if viewport {
            let v = &self.st.viewport;
            r = r.intersect(&gl_rect(v.x, v.y, v.w, v.h));
        }
        if self.st.enables.scissor_test {
            let s = &self.st.scissor;
            r = r.intersect(&gl_rect(s.x, s.y, s.w, s.h));
        }
        r
    }

    /// The per-fragment state snapshot for the current GL state.
    pub(crate) fn frag_state(&self) -> FragState {
        let c = &self.st.color;
        let mut mask = (0..4).fold(
            0u32,
            |m, i| if c.mask[i] { m | (0xff << (8 * i)) } else { m },
        );
        // Without alpha bitplanes the stored alpha stays 1 (see `opaque`).
        if self.alpha_bits == 0 {
            mask &= 0x00ff_ffff;
        }
        // glDrawBuffer(GL_NONE): no colour is written (§4.2.1).
        if self.st.pixel_rect.draw_buffer == crate::gl::GL_NONE {
            mask = 0;
        }
        let has_depth = self.fb.depth_bits > 0;
        FragState {
            depth_test: self.st.enables.depth_test && has_depth,
            depth_func: self.st.depth.func,
            depth_write: self.st.depth.mask,
            color_mask: mask,
            blend: if self.st.enables.blend {
                Some(crate::raster::fragment::Blend {
                    src_rgb: c.blend_src,
                    dst_rgb: c.blend_dst,
                    src_a: c.blend_src_alpha,
                    dst_a: c.blend_dst_alpha,
                    eq: c.blend_eq,
                    color: c.blend_color.map(crate::math::unorm8),
                })
            } else {
                None
            },
            varyings: crate::raster::setup::Varyings {
                color_sum: self.color_sum_active(),
                tex_units: self.tex_capture,
                fog: self.st.fog.enabled,
            },
            logic_op: c.logic_op_enabled.then_some(c.logic_op),
            stencil: (self.st.stencil.enabled && self.fb.stencil_bits > 0).then(|| {
                let s = &self.st.stencil;
                crate::raster::fragment::StencilState {
                    func: s.func,
                    reference: s.reference.clamp(0, 255) as u8,
                    value_mask: s.value_mask as u8,
                    write_mask: s.write_mask as u8,
                    ops: s.ops,
                }
            }),
            alpha_test: self.st.enables.alpha_test.then_some((
                self.st.color.alpha_func,
                crate::math::unorm8(self.st.color.alpha_ref),
            )),
            fog: self.st.fog.enabled.then_some(self.st.fog.params),
            tex: self.tex_stages(self.tex_capture),
            samples: self.queries.active.as_ref().map(|a| a.1.clone()),
            stipple: self.st.polygon.stipple.enabled.then(|| {
                crate::raster::stipple::StippleMask::new(&self.st.polygon.stipple, self.fb.height)
            }),
        }
    }

    /// Whether fragments add a secondary colour (§3.9): the lit specular
    /// with SEPARATE_SPECULAR_COLOR, else the current or per-vertex
    /// secondary colour with GL_COLOR_SUM and lighting off.
    pub(crate) fn color_sum_active(&self) -> bool {
        if self.st.light.enabled {
            self.st.light.separate_specular
        } else {
            self.st.enables.color_sum
        }
    }

    /// Transforms, assembles, clips, sets up and bins `verts` drawn as `mode`.
    pub(crate) fn draw_vertices(&mut self, mode: Primitive, verts: &[Vertex]) {
        self.draw_indexed(mode, verts, None)
    }

    /// [`Self::draw_vertices`] of the vertices `verts[e]` for each `e` in
    /// `elements` (when given): each vertex is lit and transformed once,
    /// however often the elements name it (glDrawElements).
    pub(crate) fn draw_indexed(
        &mut self,
        mode: Primitive,
        verts: &[Vertex],
        elements: Option<&[u32]>,
    ) {
        let t = &self.st.transform;
        let mvp = crate::prim::mvp(t.projection.top(), t.modelview.top());
        let (mut front, mut back) = (
            std::mem::take(&mut self.lit_front),
            std::mem::take(&mut self.lit_back),
        );
        let lit = self.st.light.enabled;
        let two_side = lit && self.st.light.two_side;
        if lit {
            let lighter = Lighter::new(&self.st.light, t.modelview.top());
            let one = [MaterialRun {
                start: 0,
                material: self.st.light.material,
            }];
            let runs = if self.mat_runs.is_empty() {
                &one[..]
            } else {
                &self.mat_runs[..]
            };
            lighter.shade_with(verts, runs, &mut front, &mut back, &mut self.light_scratch);
        }
        let sizes = self.point_sizes(mode, verts);
        let lit_colors = lit.then_some(&front[..]);
        let back_colors = two_side.then_some(&back[..]);
        if self.tex_capture != 0 {
            let mut cv = std::mem::take(&mut self.clip_verts);
            crate::tnl::transform(&mvp, verts, lit_colors, &mut cv);
            self.texcoords_into(verts, &mut cv);
            self.fog_into(0, verts, &mut cv);
            self.secondary_into(0, lit, &mut cv);
            self.assemble_indexed(mode, &cv, back_colors, sizes.as_deref(), elements);
            self.clip_verts = cv;
        } else {
            // Untextured: a third of the attribute bytes to move.
            let mut cv = std::mem::take(&mut self.clip_verts_untextured);
            let independent = matches!(
                mode,
                Primitive::Triangles | Primitive::Lines | Primitive::Points
            );
            if independent
                && elements.is_none()
                && back_colors.is_none()
                && sizes.is_none()
                && !self.edge_flag_capture
            {
                // Independent primitives in chunks of whole primitives:
                // each chunk's transformed vertices are still in the cache
                // when assembly reads them, where a whole batch (200k
                // triangles: 29 MB) streams through memory twice more.
                // The primitives and their order are the same.
                for start in (0..verts.len()).step_by(CHUNK_VERTS) {
                    let end = (start + CHUNK_VERTS).min(verts.len());
                    let vs = &verts[start..end];
                    let lit_chunk = lit_colors
                        .map(|l| l.get(start.min(l.len())..end.min(l.len())).unwrap_or(&[]));
                    crate::tnl::transform(&mvp, vs, lit_chunk, &mut cv);
                    self.fog_into(start, vs, &mut cv);
                    self.secondary_into(start, lit, &mut cv);
                    self.assemble(mode, &cv, None, None);
                }
            } else {
                crate::tnl::transform(&mvp, verts, lit_colors, &mut cv);
                self.fog_into(0, verts, &mut cv);
                self.secondary_into(0, lit, &mut cv);
                self.assemble_indexed(mode, &cv, back_colors, sizes.as_deref(), elements);
            }
            self.clip_verts_untextured = cv;
        }
        self.lit_front = front;
        self.lit_back = back;
        self.maybe_flush();
    }

    /// [`Self::assemble`] of `cv[e]` for each `e` in `elements`, if given.
    fn assemble_indexed<const N: usize>(
        &mut self,
        mode: Primitive,
        cv: &[ClipVert<N>],
        back: Option<&[LitColor]>,
        sizes: Option<&[f32]>,
        elements: Option<&[u32]>,
    ) {
        let Some(e) = elements else {
            return self.assemble(mode, cv, back, sizes);
        };
        let pick = |i: &u32| *i as usize;
        let cvx: Vec<ClipVert<N>> = e.iter().filter_map(|i| cv.get(pick(i)).copied()).collect();
        let backx: Option<Vec<LitColor>> =
            back.map(|b| e.iter().filter_map(|i| b.get(pick(i)).copied()).collect());
        let sizesx: Option<Vec<f32>> =
            sizes.map(|z| e.iter().filter_map(|i| z.get(pick(i)).copied()).collect());
        // The edge flags are per vertex too: index them alike.
        let flags: Vec<bool> = if self.edge_flag_capture {
            let f = &self.edge_flag_verts;
            e.iter()
                .map(|i| f.get(pick(i)).copied().unwrap_or(true))
                .collect()
        } else {
            Vec::new()
        };
        let saved = std::mem::replace(&mut self.edge_flag_verts, flags);
        self.assemble(mode, &cvx, backx.as_deref(), sizesx.as_deref());
        self.edge_flag_verts = saved;
    }

    /// What primitive processing needs of the current GL state.
    pub(crate) fn prim_state(&self) -> PrimState {
        let v = &self.st.viewport;
        let p = &self.st.polygon;
        // Mesa's state tracker gives a culled face the other face's mode,
        // so culling one face of two modes avoids the draw pipeline.
        let mut poly_mode = p.mode;
        if self.st.enables.cull_face {
            use crate::enums::Face;
            if matches!(p.cull_face, Face::Front | Face::FrontAndBack) {
                poly_mode[0] = poly_mode[1];
            }
            if matches!(p.cull_face, Face::Back | Face::FrontAndBack) {
                poly_mode[1] = poly_mode[0];
            }
        }
        let unfilled = poly_mode != [crate::enums::PolygonMode::Fill; 2];
        // llvmpipe hands unfilled and stippled polygons to Mesa's draw
        // pipeline, which then also applies the polygon offset.
        let pipeline = unfilled || p.stipple.enabled;
        let r = &self.st.raster;
        PrimState {
            viewport: [v.x as f32, v.y as f32, v.w as f32, v.h as f32],
            depth_range: [v.near as f32, v.far as f32],
            fb_h: self.fb.height,
            clip: self.draw_rect(true),
            point_line_clip: self.draw_rect(false),
            cull: if self.st.enables.cull_face {
                Some(p.cull_face)
            } else {
                None
            },
            front_face: p.front_face,
            flat: p.shade_model == crate::enums::ShadeModel::Flat,
            offset: (p.offset[0] && !pipeline).then_some((p.offset_factor, p.offset_units)),
            poly_mode,
            pipeline,
            quads_as_triangles: p.shade_model == crate::enums::ShadeModel::Smooth
                && !self.dl.replaying()
                && !self.drawing_elements,
            pipe_offset: (p.offset_factor, p.offset_units, p.offset),
            user_clip: self
                .st
                .transform
                .clip
                .clip_space(self.st.transform.projection.top()),
            // Sizes and widths are clamped to the implementation's ranges
            // (Mesa clamps them in its state) before rasterization.
            point_size: r
                .point
                .clamped(r.point_size)
                .min(crate::raster::points::MAX_POINT_SIZE),
            point_smooth: r.point_smooth,
            line: crate::raster::lines::LineStyle {
                width: r.line_width.min(crate::api::MAX_LINE_WIDTH),
                smooth: r.line_smooth,
                stipple: r.line_stipple.then_some(crate::raster::lines::Stipple {
                    pattern: r.stipple_pattern,
                    factor: r.stipple_factor,
                }),
            },
            frag: self.frag_state(),
        }
    }

    /// Assembles, clips, sets up and bins transformed vertices.
    fn assemble<const N: usize>(
        &mut self,
        mode: Primitive,
        cv: &[ClipVert<N>],
        back: Option<&[LitColor]>,
        sizes: Option<&[f32]>,
    ) {
        let ps = self.prim_state();
        let unfilled = ps.poly_mode != [crate::enums::PolygonMode::Fill; 2];
        if self.modes.mode != crate::enums::RenderMode::Render {
            // Selection and feedback: nothing is rasterized (§5.2, §5.3),
            // and the scissor rectangle does not matter.
            let mut sink = crate::feedback::ModeSink {
                modes: &mut self.modes,
                fb_h: self.fb.height as f32,
            };
            let mut asm = crate::prim::Assembler::with_sink(&ps, &mut self.scene, &mut sink);
            if let Some(b) = back {
                asm = asm.with_back_colors(b);
            }
            // Feedback and selection see the primitives that would be
            // rasterized (§5.2, §5.3): LINE/POINT polygons drop the edges
            // and vertices whose edge flag is clear (§3.5.4), as in render
            // mode. (Mesa 22.3 feeds back nothing at all for a LINE/POINT
            // polygon once any edge flag was given, even all true.)
            if unfilled && self.edge_flag_capture && self.edge_flag_verts.len() >= cv.len() {
                asm = asm.with_edge_flags(&self.edge_flag_verts);
            }
            if let Some(s) = sizes {
                asm = asm.with_point_sizes(s);
            }
            asm.run(mode, cv);
        } else if !ps.clip.is_empty() {
            let bufs = std::mem::take(&mut self.asm_buffers);
            let mut asm = crate::prim::Assembler::new(&ps, &mut self.scene)
                .with_flush(&mut self.pool, &self.fb)
                .with_buffers(bufs);
            if let Some(b) = back {
                asm = asm.with_back_colors(b);
            }
            if unfilled && self.edge_flag_capture && self.edge_flag_verts.len() >= cv.len() {
                asm = asm.with_edge_flags(&self.edge_flag_verts);
            }
            if let Some(s) = sizes {
                asm = asm.with_point_sizes(s);
            }
            asm.run(mode, cv);
            self.asm_buffers = asm.into_buffers();
        }
    }

    /// The derived size of each point (GL 1.5 §3.3) when glPointParameter
    /// attenuates sizes, from the vertex's eye-space z; None when every
    /// point has the (clamped) glPointSize.
    fn point_sizes(&self, mode: Primitive, verts: &[Vertex]) -> Option<Vec<f32>> {
        let r = &self.st.raster;
        if mode != Primitive::Points || !r.point.attenuated() {
            return None;
        }
        // Mesa clamps the attenuated size to the implementation's range as
        // well (its STATE_POINT_SIZE_CLAMPED).
        let mut p = r.point;
        p.size_min = p.size_min.max(1.0);
        p.size_max = p.size_max.min(crate::raster::points::MAX_POINT_SIZE);
        let m = self.st.transform.modelview.top();
        Some(
            verts
                .iter()
                .map(|v| {
                    let o = v.obj;
                    let z = ((m.0[2] * o[0] + m.0[6] * o[1]) + m.0[10] * o[2]) + m.0[14] * o[3];
                    p.derived_size(r.point_size, z)
                })
                .collect(),
        )
    }

    /// Texture coordinates of the textured units into the vertices'
    /// attribute slots: recorded coordinates, generated ones where texgen
    /// is on (§2.11.4), then the unit's texture matrix (§2.11.2).
    fn texcoords_into(&self, verts: &[Vertex], cv: &mut [ClipVert]) {
        use crate::raster::setup::slot;
        let mv = self.st.transform.modelview.top();
        let mut eye: Vec<[f32; 4]> = Vec::new();
        let mut eye_n: Vec<[f32; 3]> = Vec::new();
        let mut gen: Vec<[f32; 4]> = Vec::new();
        let mut m = self.tex_capture;
        let textured = self.textured_units();
        while m != 0 {
            let u = m.trailing_zeros() as usize;
            m &= m - 1;
            let mut coords: &[[f32; 4]] = &self.tex_verts[u];
            if textured & (1 << u) == 0 {
                // Unit 0 captured for feedback without a texture: Mesa feeds
                // back the coordinates as given, without texgen or matrix.
                for (c, &t) in cv.iter_mut().zip(coords) {
                    c.v[slot::TEX + 4 * u..slot::TEX + 4 * u + 4].copy_from_slice(&t);
                }
                continue;
            }
            let g = &self.st.texture.units[u].gen;
            if g.any_enabled() {
                if g.needs_eye() && eye.is_empty() {
                    eye.extend(verts.iter().map(|v| mv.transform(v.obj)));
                }
                if g.needs_normal() && eye_n.is_empty() {
                    let x = crate::light::NormalXform::new(&self.st.light, mv);
                    eye_n.extend(verts.iter().map(|v| x.apply(v.normal)));
                }
                let obj: Vec<[f32; 4]> = verts.iter().map(|v| v.obj).collect();
                gen.clear();
                gen.resize(coords.len(), [0.0; 4]);
                g.generate(&obj, &eye, &eye_n, coords, &mut gen);
                coords = &gen;
            }
            let tm = self.st.transform.texture[u].top();
            let identity = *tm == crate::math::Mat4::IDENTITY;
            for (c, &t) in cv.iter_mut().zip(coords) {
                let t = if identity { t } else { tm.transform(t) };
                c.v[slot::TEX + 4 * u..slot::TEX + 4 * u + 4].copy_from_slice(&t);
            }
        }
    }

    /// The recorded secondary colours, clamped (§2.14.8), into the
    /// secondary slots when the colour sum adds them without lighting.
    /// `cv` are the vertices from `base` on.
    fn secondary_into<const N: usize>(&self, base: usize, lit: bool, cv: &mut [ClipVert<N>]) {
        use crate::raster::setup::slot;
        if lit || !self.st.enables.color_sum {
            return;
        }
        for (c, s) in cv.iter_mut().zip(self.sec_verts.get(base..).unwrap_or(&[])) {
            for (d, &x) in c.v[slot::SECONDARY..slot::SECONDARY + 3].iter_mut().zip(s) {
                *d = x.clamp(0.0, 1.0);
            }
        }
    }

    /// The fog distance of each vertex into its fog slot (§3.10): the
    /// recorded fog coordinate, or |z_eye| (the approximation Mesa uses,
    /// FINDINGS §7), interpolated per fragment.
    /// `verts` and `cv` are the vertices from `base` on.
    fn fog_into<const N: usize>(&self, base: usize, verts: &[Vertex], cv: &mut [ClipVert<N>]) {
        use crate::raster::setup::slot;
        if !self.st.fog.enabled {
            return;
        }
        if self.st.fog.coord_src {
            for (c, &f) in cv.iter_mut().zip(self.fog_verts.get(base..).unwrap_or(&[])) {
                c.v[slot::FOG] = f;
            }
        } else {
            let m = self.st.transform.modelview.top();
            for (c, v) in cv.iter_mut().zip(verts) {
                let o = v.obj;
                let z = ((m.0[2] * o[0] + m.0[6] * o[1]) + m.0[10] * o[2]) + m.0[14] * o[3];
                c.v[slot::FOG] = z.abs();
            }
        }
    }
}
