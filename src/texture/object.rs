//! Texture objects (GL 1.5 §3.8.12): the image arrays of every level (and
//! cube face), the texture parameters of table 3.19, and completeness
//! (§3.8.10).
//!
//! Images are reference-counted and copied on write: a draw that is still
//! queued in the scene keeps the images and parameters it was issued with,
//! whatever the program changes afterwards.

use std::sync::Arc;

use super::format::{storage_of, BaseFormat, Storage};
use crate::enums::CompareFunc;
use crate::error::{Error, GlResult};
use crate::gl::*;

/// Texture binding targets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TexTarget {
    T1D,
    T2D,
    T3D,
    CubeMap,
}

impl TexTarget {
    pub fn gl(self) -> u32 {
        match self {
            TexTarget::T1D => GL_TEXTURE_1D,
            TexTarget::T2D => GL_TEXTURE_2D,
            TexTarget::T3D => GL_TEXTURE_3D,
            TexTarget::CubeMap => GL_TEXTURE_CUBE_MAP,
        }
    }
    /// Index of the target in per-unit binding arrays.
    pub fn index(self) -> usize {
        self as usize
    }
    pub fn faces(self) -> usize {
        if self == TexTarget::CubeMap {
            6
        } else {
            1
        }
    }
    /// Dimensions of the images: 1, 2 or 3.
    pub fn dims(self) -> usize {
        match self {
            TexTarget::T1D => 1,
            TexTarget::T3D => 3,
            _ => 2,
        }
    }
    pub const ALL: [TexTarget; 4] = [
        TexTarget::T1D,
        TexTarget::T2D,
        TexTarget::T3D,
        TexTarget::CubeMap,
    ];
}

impl TryFrom<u32> for TexTarget {
    type Error = Error;
    fn try_from(v: u32) -> Result<Self, Error> {
        Ok(match v {
            GL_TEXTURE_1D => TexTarget::T1D,
            GL_TEXTURE_2D => TexTarget::T2D,
            GL_TEXTURE_3D => TexTarget::T3D,
            GL_TEXTURE_CUBE_MAP => TexTarget::CubeMap,
            _ => return Err(Error::InvalidEnum),
        })
    }
}

/// Minification and magnification filters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Filter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear,
}

impl Filter {
    pub fn gl(self) -> u32 {
        match self {
            Filter::Nearest => GL_NEAREST,
            Filter::Linear => GL_LINEAR,
            Filter::NearestMipmapNearest => GL_NEAREST_MIPMAP_NEAREST,
            Filter::LinearMipmapNearest => GL_LINEAR_MIPMAP_NEAREST,
            Filter::NearestMipmapLinear => GL_NEAREST_MIPMAP_LINEAR,
            Filter::LinearMipmapLinear => GL_LINEAR_MIPMAP_LINEAR,
        }
    }
    pub fn from_gl(v: u32) -> Option<Self> {
        Some(match v {
            GL_NEAREST => Filter::Nearest,
            GL_LINEAR => Filter::Linear,
            GL_NEAREST_MIPMAP_NEAREST => Filter::NearestMipmapNearest,
            GL_LINEAR_MIPMAP_NEAREST => Filter::LinearMipmapNearest,
            GL_NEAREST_MIPMAP_LINEAR => Filter::NearestMipmapLinear,
            GL_LINEAR_MIPMAP_LINEAR => Filter::LinearMipmapLinear,
            _ => return None,
        })
    }
    pub fn uses_mipmaps(self) -> bool {
        !matches!(self, Filter::Nearest | Filter::Linear)
    }
}

/// Wrap modes (table 3.19).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

impl Wrap {
    pub fn gl(self) -> u32 {
        match self {
            Wrap::Repeat => GL_REPEAT,
            Wrap::Clamp => GL_CLAMP,
            Wrap::ClampToEdge => GL_CLAMP_TO_EDGE,
            Wrap::ClampToBorder => GL_CLAMP_TO_BORDER,
            Wrap::MirroredRepeat => GL_MIRRORED_REPEAT,
        }
    }
    pub fn from_gl(v: u32) -> Option<Self> {
        Some(match v {
            GL_REPEAT => Wrap::Repeat,
            GL_CLAMP => Wrap::Clamp,
            GL_CLAMP_TO_EDGE => Wrap::ClampToEdge,
            GL_CLAMP_TO_BORDER => Wrap::ClampToBorder,
            GL_MIRRORED_REPEAT => Wrap::MirroredRepeat,
            _ => return None,
        })
    }
}

/// The parameters of table 3.19 (and the GL 1.4 depth-texture ones).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub min_filter: Filter,
    pub mag_filter: Filter,
    /// S, T, R.
    pub wrap: [Wrap; 3],
    pub border_color: [f32; 4],
    pub priority: f32,
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub lod_bias: f32,
    pub generate_mipmap: bool,
    /// GL_TEXTURE_COMPARE_MODE is GL_COMPARE_R_TO_TEXTURE.
    pub compare: bool,
    pub compare_func: CompareFunc,
    /// GL_DEPTH_TEXTURE_MODE: LUMINANCE, INTENSITY or ALPHA.
    pub depth_mode: BaseFormat,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            min_filter: Filter::NearestMipmapLinear,
            mag_filter: Filter::Linear,
            wrap: [Wrap::Repeat; 3],
            border_color: [0.0; 4],
            priority: 1.0,
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            generate_mipmap: false,
            compare: false,
            compare_func: CompareFunc::Lequal,
            depth_mode: BaseFormat::Luminance,
        }
    }
}

/// Texel storage of one image.
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    /// Colour formats: RGBA8 per texel, laid out by `BaseFormat::texel`.
    Rgba8(Vec<[u8; 4]>),
    /// Depth formats.
    Depth(Vec<f32>),
}

/// One image array (one level of one face), border included.
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// Width, height, depth including the borders (1 for unused dimensions).
    pub size: [i32; 3],
    pub border: i32,
    /// The `internalformat` as given (reported by glGetTexLevelParameter).
    pub internal_format: i32,
    pub base: BaseFormat,
    pub texels: Texels,
}

impl TexImage {
    /// How the image's components are stored (its internal format's
    /// resolutions, [`storage_of`]).
    pub fn storage(&self) -> Storage {
        storage_of(self.internal_format).unwrap_or(Storage::full(self.base))
    }

    /// Size without the border in dimension `d` (`dims` = image dimensions).
    pub fn inner(&self, d: usize, dims: usize) -> i32 {
        if d < dims {
            self.size[d] - 2 * self.border
        } else {
            1
        }
    }

    /// Index of texel (i, j, k) in border-inclusive coordinates.
    #[inline]
    pub fn index(&self, i: i32, j: i32, k: i32) -> usize {
        ((k * self.size[1] + j) * self.size[0] + i) as usize
    }
}

/// Most levels a texture can have (log2(16384) + 1).
pub const MAX_LEVELS: usize = 15;

/// GL_MAX_TEXTURE_SIZE and GL_MAX_CUBE_MAP_TEXTURE_SIZE (as llvmpipe).
pub const MAX_SIZE: i32 = 16384;

/// GL_MAX_3D_TEXTURE_SIZE (as llvmpipe).
pub const MAX_SIZE_3D: i32 = 2048;

/// Levels of a 3D texture (log2(2048) + 1).
pub const MAX_LEVELS_3D: usize = 12;

/// A texture object: images per face and level, and parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct TexObject {
    /// The target it was first bound to (its dimensionality).
    pub target: TexTarget,
    /// `faces[face][level]`.
    pub faces: Vec<Vec<Option<Arc<TexImage>>>>,
    pub params: Params,
}

impl TexObject {
    pub fn new(target: TexTarget) -> Self {
        TexObject {
            target,
            faces: vec![vec![None; MAX_LEVELS]; target.faces()],
            params: Params::default(),
        }
    }

    pub fn image(&self, face: usize, level: usize) -> Option<&TexImage> {
        self.faces.get(face)?.get(level)?.as_deref()
    }

    /// q of §3.8.8: the last level a complete mipmap uses.
    pub fn last_level(&self) -> Option<usize> {
        let p = &self.params;
        let base = p.base_level as usize;
        let img = self.image(0, base)?;
        let dims = self.target.dims();
        let largest = (0..dims).map(|d| img.inner(d, dims)).max().unwrap_or(1);
        let levels = 32 - (largest.max(1) as u32).leading_zeros() as usize; // floor(log2)+1
        let p_last = base + levels - 1;
        Some(p_last.min(p.max_level.max(0) as usize).min(MAX_LEVELS - 1))
    }

    /// Texture completeness (GL 1.5 §3.8.10) for sampling with the current
    /// minification filter: None when the texture cannot be used (texturing
    /// is then as if disabled for the unit).
    pub fn complete(&self) -> bool {
        let p = &self.params;
        if p.base_level > p.max_level || p.base_level as usize >= MAX_LEVELS {
            return false;
        }
        let base = p.base_level as usize;
        let dims = self.target.dims();
        let Some(b0) = self.image(0, base) else {
            return false;
        };
        if (0..dims).any(|d| b0.inner(d, dims) <= 0) {
            return false;
        }
        if self.target == TexTarget::CubeMap {
            // Cube complete: identical, square base images.
            if b0.inner(0, 2) != b0.inner(1, 2) {
                return false;
            }
            for f in 1..6 {
                match self.image(f, base) {
                    Some(i)
                        if i.size == b0.size
                            && i.internal_format == b0.internal_format
                            && i.border == b0.border => {}
                    _ => return false,
                }
            }
        }
        if !p.min_filter.uses_mipmaps() {
            return true;
        }
        let Some(q) = self.last_level() else {
            return false;
        };
        for f in 0..self.target.faces() {
            let mut want: Vec<i32> = (0..dims).map(|d| b0.inner(d, dims)).collect();
            for level in base..=q {
                let Some(img) = self.image(f, level) else {
                    return false;
                };
                if img.internal_format != b0.internal_format || img.border != b0.border {
                    return false;
                }
                if (0..dims).any(|d| img.inner(d, dims) != want[d]) {
                    return false;
                }
                for w in &mut want {
                    *w = (*w / 2).max(1);
                }
            }
        }
        true
    }
}

/// Checks a level-of-detail argument (GL_INVALID_VALUE when negative or
/// beyond log2 of the largest size, §3.8.1).
pub fn check_level(level: i32) -> GlResult<usize> {
    if level < 0 || level as usize >= MAX_LEVELS {
        Err(Error::InvalidValue)
    } else {
        Ok(level as usize)
    }
}

/// [`check_level`] for a target: a 3D texture has fewer levels
/// (log2(GL_MAX_3D_TEXTURE_SIZE) + 1, §3.8.1; as Mesa).
pub fn check_level_for(t: TexTarget, level: i32) -> GlResult<usize> {
    let max = if t == TexTarget::T3D {
        MAX_LEVELS_3D
    } else {
        MAX_LEVELS
    };
    if level < 0 || level as usize >= max {
        Err(Error::InvalidValue)
    } else {
        Ok(level as usize)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(w: i32, h: i32) -> Option<Arc<TexImage>> {
        Some(Arc::new(TexImage {
            size: [w, h, 1],
            border: 0,
            internal_format: GL_RGBA as i32,
            base: BaseFormat::Rgba,
            texels: Texels::Rgba8(vec![[0; 4]; (w * h) as usize]),
        }))
    }

    #[test]
    fn mipmap_completeness() {
        let mut t = TexObject::new(TexTarget::T2D);
        t.faces[0][0] = img(8, 4);
        assert!(!t.complete(), "default min filter needs mipmaps");
        t.params.min_filter = Filter::Linear;
        assert!(t.complete());
        t.params.min_filter = Filter::LinearMipmapLinear;
        t.faces[0][1] = img(4, 2);
        t.faces[0][2] = img(2, 1);
        assert!(!t.complete());
        t.faces[0][3] = img(1, 1);
        assert_eq!(t.last_level(), Some(3));
        assert!(t.complete());
        t.faces[0][2] = img(2, 2);
        assert!(!t.complete(), "wrong size at level 2");
        t.faces[0][2] = img(2, 1);
        t.params.max_level = 1;
        t.faces[0][3] = None;
        assert!(t.complete(), "levels beyond max_level do not matter");
        t.params.base_level = 2;
        assert!(!t.complete(), "base > max");
    }

    #[test]
    fn cube_completeness_needs_six_square_faces() {
        let mut t = TexObject::new(TexTarget::CubeMap);
        t.params.min_filter = Filter::Nearest;
        for f in 0..5 {
            t.faces[f][0] = img(4, 4);
        }
        assert!(!t.complete());
        t.faces[5][0] = img(4, 4);
        assert!(t.complete());
        t.faces[5][0] = img(4, 2);
        assert!(!t.complete());
    }
}
