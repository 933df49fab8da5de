//! Pixel transfer between client memory and GL pixel groups, shared by
//! every command that takes or returns an image (glTexImage*,
//! glTexSubImage*, glGetTexImage, glDrawPixels, glReadPixels).
//!
//! - [`layout`]: where each group lives under the pixel-store parameters
//!   (§3.6.4 "Unpacking", §3.8.1 for 3D images), the buffer size, the
//!   format/type rules and their errors.
//! - [`unpack`]: client memory → RGBA (float, or 8-bit straight), depth
//!   floats, indices (§3.6.4).
//! - [`pack`]: the reverse (§4.3.2).
//! - `convert`: the conversion of one element, as Mesa performs it.
//!
//! Numeric conventions follow Mesa 22.3's OSMesa (llvmpipe) where the spec
//! leaves room or Mesa departs from the GL 1.5 formulas; each was measured
//! by the C probes in `harness/c-tests/probes/` and is cited where it is
//! used. The pixel transfer operations of §3.6.5 (scale, bias, maps) are
//! not applied here: they operate on the float groups between
//! [`unpack::unpack_rgba`] and the final conversion, or before
//! [`pack::pack_rgba`].

pub mod layout;
pub mod pack;
pub mod transfer;
pub mod unpack;

mod convert;

#[cfg(test)]
mod tests;

use crate::enums::{PixelFormat, PixelType};

/// A client image: what its memory holds and its size in groups.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientImage {
    pub format: PixelFormat,
    pub ty: PixelType,
    pub width: usize,
    pub height: usize,
    /// Images (1 for 1D and 2D images).
    pub depth: usize,
    /// Whether IMAGE_HEIGHT and SKIP_IMAGES apply (3D images, §3.8.1).
    pub three_d: bool,
}

impl ClientImage {
    /// A 1D or 2D image (glDrawPixels, glReadPixels, glTexImage1D/2D).
    pub fn new_2d(format: PixelFormat, ty: PixelType, width: usize, height: usize) -> Self {
        ClientImage {
            format,
            ty,
            width,
            height,
            depth: 1,
            three_d: false,
        }
    }

    /// A 3D image (glTexImage3D, glTexSubImage3D, glGetTexImage of a 3D texture).
    pub fn new_3d(
        format: PixelFormat,
        ty: PixelType,
        width: usize,
        height: usize,
        depth: usize,
    ) -> Self {
        ClientImage {
            format,
            ty,
            width,
            height,
            depth,
            three_d: true,
        }
    }
}
