//! Texturing (GL 1.5 §3.8): internal formats, texture objects and their
//! completeness, texture environments and functions (§3.8.13), and
//! texture coordinate generation (§2.11.4).
// Being wired into the commands and the rasterizer (issue 4); until then
// parts are unused.
#![allow(dead_code)]

pub mod env;
pub mod format;
pub mod namespace;
pub mod object;
pub mod sample;
pub mod sample_float;
pub mod texgen;

use object::TexTarget;

/// GL_MAX_TEXTURE_UNITS (as llvmpipe).
pub const MAX_UNITS: usize = crate::state::MAX_TEXTURE_UNITS;

/// The texture state of one unit (GL 1.5 table 6.x "texture" group).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct TexUnit {
    /// GL_TEXTURE_1D/2D/3D/CUBE_MAP enables, by `TexTarget::index`.
    pub enabled: [bool; 4],
    /// Bound texture names, by `TexTarget::index` (0: the default texture).
    pub bound: [u32; 4],
    pub env: env::TexEnv,
    /// Coordinate generation, with the GL_TEXTURE_GEN_* enables.
    pub gen: texgen::TexGen,
}

impl TexUnit {
    /// The target texturing uses when several are enabled: cube map over
    /// 3D over 2D over 1D (GL 1.5 §3.8.15).
    pub fn active_target(&self) -> Option<TexTarget> {
        [
            TexTarget::CubeMap,
            TexTarget::T3D,
            TexTarget::T2D,
            TexTarget::T1D,
        ]
        .into_iter()
        .find(|t| self.enabled[t.index()])
    }
}

/// Texture units and the active-unit selectors.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Texturing {
    /// glActiveTexture (server) and glClientActiveTexture (client) units.
    pub active: usize,
    pub client_active: usize,
    pub units: [TexUnit; MAX_UNITS],
}

/// What one textured unit contributes to a draw, as the rasterizer sees it:
/// the object (its images and parameters at the time of the draw), the
/// target, the base format texture functions use, the environment.
#[derive(Clone, Debug)]
pub struct Stage {
    pub unit: usize,
    pub obj: std::sync::Arc<object::TexObject>,
    pub target: TexTarget,
    /// The base format of the level-base image; a depth texture's
    /// GL_DEPTH_TEXTURE_MODE (§3.8.5).
    pub base: format::BaseFormat,
    pub env: env::TexEnv,
}

/// The textured units of a draw, in unit order, shared by every primitive
/// of the draw. Compared by identity.
#[derive(Clone, Debug)]
pub struct Stages(pub Vec<Stage>);

/// A shared `Stages`, equal only to itself (a draw's snapshot).
#[derive(Clone, Debug)]
pub struct StagesRef(pub std::sync::Arc<Stages>);

impl PartialEq for StagesRef {
    fn eq(&self, other: &Self) -> bool {
        std::sync::Arc::ptr_eq(&self.0, &other.0)
    }
}

impl std::ops::Deref for StagesRef {
    type Target = Stages;
    fn deref(&self) -> &Stages {
        &self.0
    }
}
