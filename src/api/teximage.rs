//! Texture image commands (GL 1.5 §3.8.1–3.8.3, §3.8.8 automatic mipmap
//! generation, §6.1.4 queries): glTexImage1D/2D/3D, glTexSubImage1D/2D/3D,
//! glCopyTexImage1D/2D, glCopyTexSubImage1D/2D/3D, glGetTexImage,
//! glGetTexLevelParameter, proxy targets, and the compressed-image calls
//! (no compressed formats are supported: their spec errors).

use std::sync::Arc;

use crate::api::get::GetKind;
use crate::context::Context;
use crate::dlist::compile;
use crate::enums::{PixelFormat, PixelType};
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::pixel::{layout, pack, unpack, ClientImage};
use crate::texture::format::{storage_of, BaseFormat, Storage};
use crate::texture::object::{
    check_level_for, TexImage, TexObject, TexTarget, Texels, MAX_LEVELS, MAX_SIZE, MAX_SIZE_3D,
};

/// The image a texture image command names: a level array of a texture
/// target (with its cube face), or the proxy of a target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageTarget {
    Tex(TexTarget, usize),
    Proxy(TexTarget),
}

impl ImageTarget {
    /// Decodes `target` for a command on `dims`-dimensional images (cube
    /// faces and the cube proxy are 2D). GL_INVALID_ENUM otherwise.
    pub fn decode(v: u32, dims: usize) -> GlResult<Self> {
        use ImageTarget::*;
        Ok(match (v, dims) {
            (GL_TEXTURE_1D, 1) => Tex(TexTarget::T1D, 0),
            (GL_PROXY_TEXTURE_1D, 1) => Proxy(TexTarget::T1D),
            (GL_TEXTURE_2D, 2) => Tex(TexTarget::T2D, 0),
            (GL_PROXY_TEXTURE_2D, 2) => Proxy(TexTarget::T2D),
            (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 2) => Tex(
                TexTarget::CubeMap,
                (v - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize,
            ),
            (GL_PROXY_TEXTURE_CUBE_MAP, 2) => Proxy(TexTarget::CubeMap),
            (GL_TEXTURE_3D, 3) => Tex(TexTarget::T3D, 0),
            (GL_PROXY_TEXTURE_3D, 3) => Proxy(TexTarget::T3D),
            _ => return Err(Error::InvalidEnum),
        })
    }

    pub fn target(self) -> TexTarget {
        match self {
            ImageTarget::Tex(t, _) | ImageTarget::Proxy(t) => t,
        }
    }

    fn face(self) -> usize {
        match self {
            ImageTarget::Tex(_, f) => f,
            ImageTarget::Proxy(_) => 0,
        }
    }
}

/// The client image a texture command reads or writes.
pub struct PixelData<'a> {
    pub format: PixelFormat,
    pub ty: PixelType,
    /// None: no data (glTexImage with NULL: contents undefined, zero here).
    pub data: Option<&'a [u8]>,
}

/// Formats a texture image may be specified with (§3.8.1): colour and
/// depth data, and colour indices (GL_BITMAP too), which become RGBA
/// through the index maps as glDrawPixels' do (§3.6.5); GL_STENCIL_INDEX
/// is not allowed (GL_INVALID_ENUM, as the reference page says).
fn check_format(format: PixelFormat, ty: PixelType) -> GlResult {
    if format == PixelFormat::StencilIndex {
        return Err(Error::InvalidEnum);
    }
    layout::validate(format, ty)
}

/// Formats glGetTexImage returns (§6.1.4: colour or depth, no indices).
fn check_get_format(format: PixelFormat, ty: PixelType) -> GlResult {
    if matches!(format, PixelFormat::ColorIndex | PixelFormat::StencilIndex)
        || ty == PixelType::Bitmap
    {
        return Err(Error::InvalidEnum);
    }
    layout::validate(format, ty)
}

/// Depth formats go with depth internal formats only (§3.8.1).
fn check_depth(base: BaseFormat, format: PixelFormat, target: TexTarget) -> GlResult {
    let depth_data = format == PixelFormat::DepthComponent;
    if (base == BaseFormat::Depth) != depth_data {
        return Err(Error::InvalidOperation);
    }
    if base == BaseFormat::Depth && !matches!(target, TexTarget::T1D | TexTarget::T2D) {
        return Err(Error::InvalidOperation);
    }
    Ok(())
}

/// The border and the signs of the sizes (§3.8.1), checked before the
/// format and type, as Mesa does; errors for proxies too.
fn check_border_dims(t: TexTarget, size: [i32; 3], border: i32) -> GlResult {
    if !(0..=1).contains(&border) || size.iter().take(t.dims()).any(|&s| s < 0) {
        return Err(Error::InvalidValue);
    }
    Ok(())
}

/// Whether an image of `size` is one `level` of `t` may hold (§3.8.1: at
/// most 2^(k−level) + 2·border texels per dimension, k = log2 of the
/// largest size; non-power-of-two sizes accepted, as with
/// ARB_texture_non_power_of_two; cube faces square). A proxy of an image
/// that is not becomes empty; a real target gets GL_INVALID_VALUE.
fn legal_size(t: TexTarget, level: usize, size: [i32; 3], border: i32) -> bool {
    let max = if t == TexTarget::T3D {
        MAX_SIZE_3D
    } else {
        MAX_SIZE
    } >> level;
    let fits = size
        .iter()
        .take(t.dims())
        .all(|&s| s <= max + 2 * border && !(s > 0 && s - 2 * border < 0));
    fits && (t != TexTarget::CubeMap || size[0] == size[1])
}

/// Width/height/depth and border checks of §3.8.1 for a level.
fn check_size(t: TexTarget, level: usize, size: [i32; 3], border: i32) -> GlResult {
    check_border_dims(t, size, border)?;
    if !legal_size(t, level, size, border) {
        return Err(Error::InvalidValue);
    }
    Ok(())
}

fn client_image(p: &PixelData, size: [i32; 3], dims: usize) -> ClientImage {
    let (w, h, d) = (size[0] as usize, size[1] as usize, size[2] as usize);
    if dims == 3 {
        ClientImage::new_3d(p.format, p.ty, w, h, d)
    } else {
        ClientImage::new_2d(p.format, p.ty, w, h)
    }
}

/// Allocates `n` elements, GL_OUT_OF_MEMORY when impossible.
fn alloc<T: Clone>(n: usize, v: T) -> GlResult<Vec<T>> {
    let mut out = Vec::new();
    out.try_reserve_exact(n).map_err(|_| Error::OutOfMemory)?;
    out.resize(n, v);
    Ok(out)
}

impl Context {
    /// What glTexImage checks before its format and type (Mesa's order):
    /// the level (a 3D texture has fewer), the border, negative sizes
    /// (unused dimensions ignored). Returns the level.
    pub fn tex_image_precheck(
        &self,
        target: ImageTarget,
        level: i32,
        size: [i32; 3],
        border: i32,
    ) -> GlResult<usize> {
        let t = target.target();
        let level = check_level_for(t, level)?;
        check_border_dims(t, size, border)?;
        Ok(level)
    }

    /// What glTexSubImage checks before its format and type (Mesa's
    /// order): a proxy target (GL_INVALID_ENUM), the level, negative
    /// sizes, then a missing level image (GL_INVALID_OPERATION). While a
    /// display list is being compiled only the arguments are checked:
    /// the image is looked up when the list runs.
    pub fn tex_sub_image_precheck(
        &self,
        target: ImageTarget,
        level: i32,
        size: [i32; 3],
    ) -> GlResult<usize> {
        if let ImageTarget::Proxy(_) = target {
            return Err(Error::InvalidEnum);
        }
        let t = target.target();
        let level = check_level_for(t, level)?;
        if size.iter().take(t.dims()).any(|&s| s < 0) {
            return Err(Error::InvalidValue);
        }
        if !self.dl.compiling() && self.bound_texture(t).image(target.face(), level).is_none() {
            return Err(Error::InvalidOperation);
        }
        Ok(level)
    }

    /// The level checks of glGetTexImage and glGetTexLevelParameter (a
    /// 3D texture has fewer levels), before their other arguments.
    pub fn tex_level_precheck(&self, target: ImageTarget, level: i32) -> GlResult<usize> {
        check_level_for(target.target(), level)
    }

    fn unpack_texels(
        &self,
        storage: Storage,
        p: &PixelData,
        size: [i32; 3],
        dims: usize,
    ) -> GlResult<Texels> {
        let n = size.iter().map(|&s| s.max(0) as usize).product::<usize>();
        let img = client_image(p, size, dims);
        Ok(match (storage.base, p.data) {
            (BaseFormat::Depth, None) => Texels::Depth(alloc(n, 0.0)?),
            (BaseFormat::Depth, Some(src)) => {
                let mut v = Vec::new();
                v.try_reserve_exact(n).map_err(|_| Error::OutOfMemory)?;
                unpack::unpack_depth(&self.st.unpack, &img, src, &mut v)?;
                let tr = &self.st.transfer;
                Texels::Depth(v.into_iter().map(|z| tr.depth(z).clamp(0.0, 1.0)).collect())
            }
            (_, None) => Texels::Rgba8(alloc(n, storage.store([0, 0, 0, 255]))?),
            (_, Some(src)) if p.format == PixelFormat::ColorIndex => {
                // Indices through INDEX_SHIFT/OFFSET and the I_TO_RGBA maps
                // (§3.6.5 "Color Index Lookup"), as glDrawPixels does.
                let mut ix = Vec::new();
                ix.try_reserve_exact(n).map_err(|_| Error::OutOfMemory)?;
                unpack::unpack_index(&self.st.unpack, &img, src, &mut ix)?;
                let tr = &self.st.transfer;
                Texels::Rgba8(
                    ix.into_iter()
                        .map(|i| storage.store_float(tr.index_to_rgba(i)))
                        .collect(),
                )
            }
            (_, Some(src))
                if !self.st.transfer.color_identity()
                    || (storage.reduced() && p.ty == PixelType::Float) =>
            {
                // Pixel transfer (§3.6.5) on the float groups, then clamp
                // and convert (§3.6.4 "Final Conversion"); float data for
                // a reduced format is quantized from the float too.
                let mut f = Vec::new();
                f.try_reserve_exact(n).map_err(|_| Error::OutOfMemory)?;
                unpack::unpack_rgba(&self.st.unpack, &img, src, &mut f)?;
                let tr = &self.st.transfer;
                Texels::Rgba8(
                    f.into_iter()
                        .map(|c| storage.store_float(tr.color(c)))
                        .collect(),
                )
            }
            (_, Some(src)) => {
                let mut v = Vec::new();
                v.try_reserve_exact(n).map_err(|_| Error::OutOfMemory)?;
                unpack::unpack_rgba8(&self.st.unpack, &img, src, &mut v)?;
                for t in &mut v {
                    *t = storage.store(*t);
                }
                Texels::Rgba8(v)
            }
        })
    }

    /// The object a non-proxy target of the active unit names, or the
    /// proxy object of a proxy target, to run `f` on (copy on write).
    fn with_image_object<R>(
        &mut self,
        t: ImageTarget,
        f: impl FnOnce(&mut TexObject) -> GlResult<R>,
    ) -> GlResult<R> {
        match t {
            ImageTarget::Tex(target, _) => self.with_bound_texture(target, f),
            ImageTarget::Proxy(target) => f(&mut self.tex_proxies[target.index()]),
        }
    }

    /// glTexImage1D/2D/3D (`size` unused dimensions 1). With a proxy
    /// target, an image too large is recorded as empty instead of failing
    /// (§3.8.11).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        internal_format: i32,
        size: [i32; 3],
        border: i32,
        p: &PixelData,
    ) -> GlResult {
        // §5.4: proxy targets execute immediately; others copy the client
        // image as the pixel store of compile time reads it.
        if !matches!(target, ImageTarget::Proxy(_)) {
            compile!(
                self,
                [
                    data = p.data.map(<[u8]>::to_vec),
                    unpack = self.st.unpack,
                    format = p.format,
                    ty = p.ty
                ],
                |c| c.with_unpack(unpack, |c| c.tex_image(
                    target,
                    level,
                    internal_format,
                    size,
                    border,
                    &PixelData {
                        format,
                        ty,
                        data: data.as_deref()
                    }
                ))
            );
        }
        self.outside_begin_end()?;
        let t = target.target();
        let dims = t.dims();
        let size = [
            size[0],
            if dims > 1 { size[1] } else { 1 },
            if dims > 2 { size[2] } else { 1 },
        ];
        // Mesa's order (the spec gives none): level, border and sizes,
        // format and type, internal format, their agreement, then whether
        // the size fits the level.
        let level = self.tex_image_precheck(target, level, size, border)?;
        check_format(p.format, p.ty)?;
        let storage = storage_of(internal_format)?;
        let base = storage.base;
        check_depth(base, p.format, t)?;
        if let ImageTarget::Proxy(_) = target {
            let ok = legal_size(t, level, size, border);
            let img = TexImage {
                size: if ok { size } else { [0, 0, 0] },
                border: if ok { border } else { 0 },
                internal_format: if ok { internal_format } else { 0 },
                base,
                texels: Texels::Rgba8(Vec::new()),
            };
            let proxy = &mut self.tex_proxies[t.index()];
            for f in 0..t.faces() {
                proxy.faces[f][level] = Some(Arc::new(img.clone()));
            }
            return Ok(());
        }
        check_size(t, level, size, border)?;
        let texels = self.unpack_texels(storage, p, size, dims)?;
        let img = TexImage {
            size,
            border,
            internal_format,
            base,
            texels,
        };
        let face = target.face();
        self.with_image_object(target, |o| {
            o.faces[face][level] = if size.iter().take(dims).any(|&s| s == 0) {
                None
            } else {
                Some(Arc::new(img))
            };
            regenerate(o, level, face);
            Ok(())
        })
    }

    /// glTexSubImage1D/2D/3D: replaces the texels of a region (offsets
    /// may reach into the border, §3.8.2).
    pub fn tex_sub_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        offset: [i32; 3],
        size: [i32; 3],
        p: &PixelData,
    ) -> GlResult {
        compile!(
            self,
            [
                data = p.data.map(<[u8]>::to_vec),
                unpack = self.st.unpack,
                format = p.format,
                ty = p.ty
            ],
            |c| c.with_unpack(unpack, |c| c.tex_sub_image(
                target,
                level,
                offset,
                size,
                &PixelData {
                    format,
                    ty,
                    data: data.as_deref()
                }
            ))
        );
        self.outside_begin_end()?;
        let t = target.target();
        let dims = t.dims();
        let size = [
            size[0],
            if dims > 1 { size[1] } else { 1 },
            if dims > 2 { size[2] } else { 1 },
        ];
        let offset = [
            offset[0],
            if dims > 1 { offset[1] } else { 0 },
            if dims > 2 { offset[2] } else { 0 },
        ];
        // Mesa's order: level, sizes, a level to replace, format and
        // type, their agreement with the image, then the region.
        let level = self.tex_sub_image_precheck(target, level, size)?;
        check_format(p.format, p.ty)?;
        let face = target.face();
        let obj = self.bound_texture(t);
        let img = obj.image(face, level).ok_or(Error::InvalidOperation)?;
        check_depth(img.base, p.format, t)?;
        let b = img.border;
        for d in 0..dims {
            if offset[d] < -b || offset[d] + size[d] > img.size[d] - b {
                return Err(Error::InvalidValue);
            }
        }
        if size.iter().take(dims).any(|&s| s == 0) {
            return Ok(());
        }
        let texels = self.unpack_texels(img.storage(), p, size, dims)?;
        self.store_region(target, level, offset, size, &texels)
    }

    /// Writes `src` (`size` texels, row-major) into `level` of `target` at
    /// border-relative `offset` (unused dimensions 0), then regenerates
    /// the mipmaps if that level is the base of a GL_GENERATE_MIPMAP
    /// texture (§3.8.8).
    fn store_region(
        &mut self,
        target: ImageTarget,
        level: usize,
        offset: [i32; 3],
        size: [i32; 3],
        src: &Texels,
    ) -> GlResult {
        let face = target.face();
        let dims = target.target().dims();
        self.with_image_object(target, |o| {
            let Some(slot) = o.faces[face][level].as_mut() else {
                return Err(Error::InvalidOperation);
            };
            let img = Arc::make_mut(slot);
            let b = img.border;
            let origin: [i32; 3] =
                std::array::from_fn(|d| if d < dims { offset[d] + b } else { 0 });
            let mut n = 0;
            for k in 0..size[2] {
                for j in 0..size[1] {
                    for i in 0..size[0] {
                        let idx = img.index(origin[0] + i, origin[1] + j, origin[2] + k);
                        match (&mut img.texels, src) {
                            (Texels::Rgba8(d), Texels::Rgba8(s)) => d[idx] = s[n],
                            (Texels::Depth(d), Texels::Depth(s)) => d[idx] = s[n],
                            _ => {}
                        }
                        n += 1;
                    }
                }
            }
            regenerate(o, level, face);
            Ok(())
        })
    }

    /// The framebuffer rectangle at GL window (x, y), `w`×`h`, bottom row
    /// first, as RGBA8 or depth; pixels outside the framebuffer read as 0.
    fn read_rect(&mut self, x: i32, y: i32, w: i32, h: i32, depth: bool) -> GlResult<Texels> {
        self.flush_scene();
        let n = (w.max(0) as usize) * (h.max(0) as usize);
        let mut rgba = if depth {
            Vec::new()
        } else {
            alloc(n, [0u8; 4])?
        };
        let mut z = if depth { alloc(n, 0.0f32)? } else { Vec::new() };
        let (fw, fh) = (self.fb.width, self.fb.height);
        let gx0 = x.max(0);
        let gx1 = x.saturating_add(w).min(fw);
        for gy in y.max(0)..y.saturating_add(h).min(fh) {
            if gx0 >= gx1 {
                break;
            }
            let row = fh - 1 - gy;
            let dst = (gy - y) as usize * w as usize;
            self.fb
                .for_each_span(gx0, row, gx1 - gx0, 1, |tile, _, sx, cnt, i| {
                    for k in 0..cnt as usize {
                        let o = dst + (sx + k as i32 - x) as usize;
                        if depth {
                            z[o] = tile
                                .depth
                                .get(i + k)
                                .map_or(0.0, |&d| d as f32 / 16_777_215.0);
                        } else {
                            rgba[o] = crate::framebuffer::unpack_rgba(tile.color[i + k]);
                        }
                    }
                });
        }
        Ok(if depth {
            Texels::Depth(z)
        } else {
            Texels::Rgba8(rgba)
        })
    }

    /// glCopyTexImage1D/2D: a new image from the framebuffer rectangle.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        internal_format: i32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        border: i32,
    ) -> GlResult {
        compile!(self, |c| c.copy_tex_image(
            target,
            level,
            internal_format,
            x,
            y,
            w,
            h,
            border
        ));
        self.outside_begin_end()?;
        if let ImageTarget::Proxy(_) = target {
            return Err(Error::InvalidEnum);
        }
        let t = target.target();
        let level = check_level_for(t, level)?;
        let dims = t.dims();
        let size = [w, if dims > 1 { h } else { 1 }, 1];
        check_border_dims(t, size, border)?;
        let storage = storage_of(internal_format)?;
        let base = storage.base;
        check_size(t, level, size, border)?;
        if base == BaseFormat::Depth && self.fb.depth_bits == 0 {
            return Err(Error::InvalidOperation);
        }
        let texels = self.read_texels(x, y, size[0], size[1], storage)?;
        let img = TexImage {
            size,
            border,
            internal_format,
            base,
            texels,
        };
        let face = target.face();
        self.with_image_object(target, |o| {
            o.faces[face][level] = (size[0] > 0 && size[1] > 0).then(|| Arc::new(img));
            regenerate(o, level, face);
            Ok(())
        })
    }

    /// glCopyTexSubImage1D/2D/3D: a region of an image (slice `offset[2]`
    /// of a 3D texture) from the framebuffer.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        offset: [i32; 3],
        x: i32,
        y: i32,
        w: i32,
        h: i32,
    ) -> GlResult {
        compile!(self, |c| c
            .copy_tex_sub_image(target, level, offset, x, y, w, h));
        self.outside_begin_end()?;
        if let ImageTarget::Proxy(_) = target {
            return Err(Error::InvalidEnum);
        }
        let t = target.target();
        let level = check_level_for(t, level)?;
        if w < 0 || h < 0 {
            return Err(Error::InvalidValue);
        }
        let dims = t.dims();
        let h = if dims > 1 { h } else { 1 };
        let face = target.face();
        let obj = self.bound_texture(t);
        let img = obj.image(face, level).ok_or(Error::InvalidOperation)?;
        let b = img.border;
        let size = [w, h, 1];
        for d in 0..dims.min(2) {
            if offset[d] < -b || offset[d] + size[d] > img.size[d] - b {
                return Err(Error::InvalidValue);
            }
        }
        if dims == 3 && (offset[2] < -b || offset[2] >= img.size[2] - b) {
            return Err(Error::InvalidValue);
        }
        let storage = img.storage();
        if w == 0 || h == 0 {
            return Ok(());
        }
        let src = self.read_texels(x, y, w, h, storage)?;
        self.store_region(target, level, offset, size, &src)
    }

    /// glGetTexImage: the image (border included) packed with the pack
    /// parameters into `out`. GL_INVALID_OPERATION if `out` is too small.
    pub fn get_tex_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        format: PixelFormat,
        ty: PixelType,
        out: &mut [u8],
    ) -> GlResult {
        self.outside_begin_end()?;
        if let ImageTarget::Proxy(_) = target {
            return Err(Error::InvalidEnum);
        }
        let t = target.target();
        let level = check_level_for(t, level)?;
        check_get_format(format, ty)?;
        let obj = self.bound_texture(t);
        let Some(img) = obj.image(target.face(), level) else {
            return Ok(());
        };
        let dims = t.dims();
        let p = PixelData {
            format,
            ty,
            data: None,
        };
        let ci = client_image(&p, img.size, dims);
        match &img.texels {
            Texels::Depth(z) => {
                if format != PixelFormat::DepthComponent {
                    return Err(Error::InvalidOperation);
                }
                pack::pack_depth(&self.st.pack, &ci, z, out)
            }
            Texels::Rgba8(c) => {
                if format == PixelFormat::DepthComponent {
                    return Err(Error::InvalidOperation);
                }
                // The components a base format lacks read back as 0 (1 for
                // alpha), luminance as L (§6.1.4, table 6.1? Mesa: L = R).
                let groups: Vec<[u8; 4]> = c.iter().map(|&t| from_base(img.base, t)).collect();
                pack::pack_rgba8(&self.st.pack, &ci, &groups, pack::Luminance::Red, out)
            }
        }
    }

    /// Bytes glGetTexImage writes for `level` of `target` in `format`/`ty`
    /// with the current pack parameters (0 for an empty level).
    pub fn tex_image_size(
        &self,
        target: ImageTarget,
        level: i32,
        format: PixelFormat,
        ty: PixelType,
    ) -> usize {
        let t = target.target();
        let obj = self.bound_texture(t);
        let Some(img) = check_level_for(t, level)
            .ok()
            .and_then(|l| obj.image(target.face(), l))
        else {
            return 0;
        };
        let p = PixelData {
            format,
            ty,
            data: None,
        };
        let ci = client_image(&p, img.size, t.dims());
        layout::Layout::new(&self.st.pack, &ci).map_or(0, |l| l.size)
    }

    /// glGetTexLevelParameter{if}v.
    pub fn get_tex_level_parameter(
        &self,
        target: ImageTarget,
        level: i32,
        pname: u32,
    ) -> GlResult<(GetKind, Vec<f64>)> {
        self.outside_begin_end()?;
        let t = target.target();
        let level = check_level_for(t, level)?;
        let obj = match target {
            ImageTarget::Tex(t, _) => self.bound_texture(t),
            ImageTarget::Proxy(t) => Arc::new(self.tex_proxies[t.index()].clone()),
        };
        let img = obj.image(target.face(), level);
        let dims = t.dims();
        let int = |v: i32| (GetKind::Int, vec![v as f64]);
        let size = |d: usize| {
            img.map_or(0, |i| {
                if d < dims {
                    i.size[d]
                } else {
                    i32::from(i.size[0] > 0)
                }
            })
        };
        let sizes = img.map_or([0; 7], |i| {
            if i.size[0] == 0 {
                [0; 7]
            } else {
                i.storage().sizes()
            }
        });
        Ok(match pname {
            GL_TEXTURE_WIDTH => int(size(0)),
            GL_TEXTURE_HEIGHT => int(size(1)),
            GL_TEXTURE_DEPTH => int(size(2)),
            GL_TEXTURE_BORDER => int(img.map_or(0, |i| i.border)),
            GL_TEXTURE_INTERNAL_FORMAT => int(img.map_or(1, |i| i.internal_format)),
            GL_TEXTURE_RED_SIZE => int(sizes[0] as i32),
            GL_TEXTURE_GREEN_SIZE => int(sizes[1] as i32),
            GL_TEXTURE_BLUE_SIZE => int(sizes[2] as i32),
            GL_TEXTURE_ALPHA_SIZE => int(sizes[3] as i32),
            GL_TEXTURE_LUMINANCE_SIZE => int(sizes[4] as i32),
            GL_TEXTURE_INTENSITY_SIZE => int(sizes[5] as i32),
            GL_TEXTURE_DEPTH_SIZE => int(sizes[6] as i32),
            GL_TEXTURE_COMPRESSED => (GetKind::Bool, vec![0.0]),
            // No image is compressed (§6.1.4).
            GL_TEXTURE_COMPRESSED_IMAGE_SIZE => return Err(Error::InvalidOperation),
            _ => return Err(Error::InvalidEnum),
        })
    }

    /// glCompressedTexImage*/glCompressedTexSubImage*: no compressed
    /// internal format is supported (GL_NUM_COMPRESSED_TEXTURE_FORMATS is
    /// 0), so every `internalformat`/`format` is GL_INVALID_ENUM; a bad
    /// target is GL_INVALID_ENUM as well.
    pub fn compressed_tex_image(&mut self, target: u32, dims: usize) -> GlResult {
        compile!(self, |c| c.compressed_tex_image(target, dims));
        self.outside_begin_end()?;
        ImageTarget::decode(target, dims)?;
        Err(Error::InvalidEnum)
    }

    /// glGetCompressedTexImage: no image is compressed, so
    /// GL_INVALID_OPERATION (§6.1.4) after the target and level checks.
    pub fn get_compressed_tex_image(&self, target: u32, level: i32) -> GlResult {
        self.outside_begin_end()?;
        let t = ImageTarget::decode(target, 2)
            .or_else(|_| ImageTarget::decode(target, 1))
            .or_else(|_| ImageTarget::decode(target, 3))?;
        if let ImageTarget::Proxy(_) = t {
            return Err(Error::InvalidEnum);
        }
        check_level_for(t.target(), level)?;
        Err(Error::InvalidOperation)
    }

    /// Framebuffer texels for a copy into a `base` texture: read, pixel
    /// transfer (glCopyTexImage transfers like glCopyPixels, §3.8.2), then
    /// the base format's texel layout.
    fn read_texels(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        storage: Storage,
    ) -> GlResult<Texels> {
        let mut t = self.read_rect(x, y, w, h, storage.base == BaseFormat::Depth)?;
        self.transfer_texels(&mut t);
        if let Texels::Rgba8(v) = &mut t {
            for c in v.iter_mut() {
                *c = storage.store_rendered(*c);
            }
        }
        Ok(t)
    }

    /// Pixel transfer (§3.6.5) on texels copied from the framebuffer.
    fn transfer_texels(&self, t: &mut Texels) {
        let tr = &self.st.transfer;
        match t {
            Texels::Rgba8(v) if !tr.color_identity() => {
                for c in v.iter_mut() {
                    let f = c.map(|x| x as f32 * (1.0 / 255.0));
                    *c = tr.color(f).map(crate::math::unorm8);
                }
            }
            Texels::Depth(v) if !tr.depth_identity() => {
                for z in v.iter_mut() {
                    *z = tr.depth(*z).clamp(0.0, 1.0);
                }
            }
            _ => {}
        }
    }
}

/// A stored texel as glGetTexImage reports it: the base format's
/// components (L and I in R), the others 0, alpha 1.
fn from_base(base: BaseFormat, t: [u8; 4]) -> [u8; 4] {
    match base {
        BaseFormat::Alpha => [0, 0, 0, t[3]],
        BaseFormat::Luminance => [t[0], 0, 0, 255],
        BaseFormat::LuminanceAlpha => [t[0], 0, 0, t[3]],
        BaseFormat::Intensity => [t[0], 0, 0, 255],
        BaseFormat::Rgb => [t[0], t[1], t[2], 255],
        BaseFormat::Rgba | BaseFormat::Depth => t,
    }
}

/// Rebuilds the mipmaps after `level` of `face` changed, if that is the
/// base level of a GL_GENERATE_MIPMAP texture (§3.8.8).
fn regenerate(o: &mut TexObject, level: usize, face: usize) {
    if o.params.generate_mipmap && level == o.params.base_level as usize {
        generate_mipmaps(o, face);
    }
}

/// GL_GENERATE_MIPMAP (§3.8.8): levels base+1 … p of `face` from the base
/// level, each texel the bilinear sample at the centre of its 2×2 block of
/// the level above (what llvmpipe's blit-based generation computes: two
/// 8-bit lerps with weight ½), clamped at odd edges.
fn generate_mipmaps(o: &mut TexObject, face: usize) {
    let base = o.params.base_level as usize;
    let dims = o.target.dims();
    let Some(b) = o.faces[face].get(base).cloned().flatten() else {
        return;
    };
    let mut prev = (*b).clone();
    let storage = prev.storage();
    // Borders are not used in sampling; the derived levels have the same
    // border width with the border texels copied from the inner edge.
    let mut level = base;
    loop {
        let inner: Vec<i32> = (0..3).map(|d| prev.inner(d, dims)).collect();
        if inner.iter().take(dims).all(|&s| s <= 1) || level + 1 >= MAX_LEVELS {
            break;
        }
        let next_inner: Vec<i32> = inner.iter().map(|&s| (s / 2).max(1)).collect();
        let bw = prev.border;
        let size = [
            next_inner[0] + 2 * bw,
            if dims > 1 { next_inner[1] + 2 * bw } else { 1 },
            if dims > 2 { next_inner[2] + 2 * bw } else { 1 },
        ];
        let n = (size[0] * size[1] * size[2]) as usize;
        let texels = match &prev.texels {
            Texels::Rgba8(_) => Texels::Rgba8(vec![[0; 4]; n]),
            Texels::Depth(_) => Texels::Depth(vec![0.0; n]),
        };
        let mut next = TexImage {
            size,
            border: bw,
            internal_format: prev.internal_format,
            base: prev.base,
            texels,
        };
        let pick = |i: i32, n_prev: i32, n_next: i32| -> (i32, i32) {
            if n_prev == n_next {
                (i, i)
            } else {
                (2 * i, (2 * i + 1).min(n_prev - 1))
            }
        };
        for k in 0..next_inner[2].max(1) {
            for j in 0..next_inner[1].max(1) {
                for i in 0..next_inner[0] {
                    let (i0, i1) = pick(i, inner[0], next_inner[0]);
                    let (j0, j1) = if dims > 1 {
                        pick(j, inner[1], next_inner[1])
                    } else {
                        (0, 0)
                    };
                    let (k0, k1) = if dims > 2 {
                        pick(k, inner[2], next_inner[2])
                    } else {
                        (0, 0)
                    };
                    let at = |img: &TexImage, i: i32, j: i32, k: i32| {
                        img.index(
                            i + bw,
                            j + bw * (dims > 1) as i32,
                            k + bw * (dims > 2) as i32,
                        )
                    };
                    let dst = at(&next, i, j, k);
                    match (&prev.texels, &mut next.texels) {
                        (Texels::Rgba8(s), Texels::Rgba8(d)) => {
                            let avg2 = |a: [u8; 4], b: [u8; 4]| -> [u8; 4] {
                                std::array::from_fn(|c| {
                                    ((a[c] as u32 * 128 + b[c] as u32 * 128 + 128) >> 8) as u8
                                })
                            };
                            let slice = |k: i32| {
                                let r0 = avg2(s[at(&prev, i0, j0, k)], s[at(&prev, i1, j0, k)]);
                                let r1 = avg2(s[at(&prev, i0, j1, k)], s[at(&prev, i1, j1, k)]);
                                avg2(r0, r1)
                            };
                            // Each level is stored at the image's resolution
                            // (llvmpipe renders it into a texture of that format).
                            d[dst] = storage.store_rendered(if dims > 2 {
                                avg2(slice(k0), slice(k1))
                            } else {
                                slice(k0)
                            });
                        }
                        (Texels::Depth(s), Texels::Depth(d)) => {
                            let v = [
                                s[at(&prev, i0, j0, k0)],
                                s[at(&prev, i1, j0, k0)],
                                s[at(&prev, i0, j1, k1)],
                                s[at(&prev, i1, j1, k1)],
                            ];
                            d[dst] = v.iter().sum::<f32>() * 0.25;
                        }
                        _ => {}
                    }
                }
            }
        }
        level += 1;
        o.faces[face][level] = Some(Arc::new(next.clone()));
        prev = next;
    }
}

impl Context {
    /// Bytes of client memory a texture image command reads for `size`
    /// with the current unpack parameters (0 for an empty or invalid
    /// image: the command itself reports the error).
    pub fn tex_data_size(
        &self,
        format: PixelFormat,
        ty: PixelType,
        size: [i32; 3],
        dims: usize,
    ) -> usize {
        if size.iter().any(|&s| s <= 0) {
            return 0;
        }
        let p = PixelData {
            format,
            ty,
            data: None,
        };
        let ci = client_image(&p, size, dims);
        layout::Layout::new(&self.st.unpack, &ci).map_or(0, |l| l.size)
    }
}

impl Context {
    /// A 2D texture level (or cube face) from an image, as glTexImage2D
    /// with GL_RGBA/GL_UNSIGNED_BYTE data: the image's top row becomes the
    /// texture's last row (images store rows top first, GL bottom first).
    /// The unpack pixel-store parameters do not apply.
    pub fn tex_image_from(
        &mut self,
        target: ImageTarget,
        level: i32,
        internal_format: u32,
        img: &image::RgbaImage,
    ) -> GlResult {
        let (w, h) = (img.width() as usize, img.height() as usize);
        let mut rows = Vec::with_capacity(w * h * 4);
        for y in (0..h).rev() {
            rows.extend_from_slice(&img.as_raw()[y * w * 4..(y + 1) * w * 4]);
        }
        let saved = std::mem::take(&mut self.st.unpack);
        let r = self.tex_image(
            target,
            level,
            internal_format as i32,
            [w as i32, h as i32, 1],
            0,
            &PixelData {
                format: PixelFormat::Rgba,
                ty: PixelType::UnsignedByte,
                data: Some(&rows),
            },
        );
        self.st.unpack = saved;
        r
    }

    /// Loads a PNG (or any format the `image` crate reads) into a 2D
    /// texture level: [`Context::tex_image_from`] of the decoded image.
    pub fn tex_image_from_file(
        &mut self,
        target: ImageTarget,
        level: i32,
        internal_format: u32,
        path: impl AsRef<std::path::Path>,
    ) -> image::ImageResult<GlResult> {
        let img = image::open(path)?.to_rgba8();
        Ok(self.tex_image_from(target, level, internal_format, &img))
    }
}
