//! softgl: a software implementation of the OpenGL 1.5 fixed-function
//! pipeline. See README.md for the tour and ARCHITECTURE.md for the map.
//!
//! The Rust API is the `Context` type: build one, call GL commands as
//! methods (typed enums in, `Result<_, Error>` out), read the image back.

pub mod gl;

mod api;
mod array;
mod buffer;
mod clip_planes;
mod context;
mod cpu;
mod dlist;
mod enums;
mod error;
mod eval;
mod feedback;
mod framebuffer;
mod light;
mod math;
mod names;
// glReadPixels uses pack; unpack and the float paths wait for glTexImage*
// and glDrawPixels.
mod pixel;
mod prim;
mod query;
mod raster;
mod select;
mod state;
mod texture;
mod tnl;

pub use api::render_mode::{ModeValues, RenderModeResult};
pub use api::{AccumOp, BufferChannel, BufferFormat, Elements, GetKind, PixelRect, RasterPos};
pub use api::{ImageTarget, PixelData, PointParam};
pub use api::{QueryObjectParam, QueryParam, QueryTarget};
pub use array::{
    ArrayPointer, ArrayType, Batch, ClientArray, ClientMemory, GatherMask, IndexType, Indices,
    InterleavedFormat, Sourced,
};
pub use buffer::{BufferAccess, BufferParam, BufferTarget, BufferUsage};
pub use context::{Context, ContextBuilder, ShareGroup};
pub use dlist::ListMode;
pub use enums::*;
pub use error::{Error, GlResult};
pub use eval::{MapKind, MapQuery, MapTarget, MeshMode, MAX_EVAL_ORDER};
pub use query::COUNTER_BITS as QUERY_COUNTER_BITS;
pub use select::MAX_NAME_STACK_DEPTH;
pub use texture::object::TexTarget;

pub use pixel::layout::decode_format_type;
pub use pixel::transfer::{
    is_color_map as pixel_map_is_color, map_index as pixel_map_index, MAX_MAP as MAX_PIXEL_MAP,
};

/// Integer → float colour conversions of GL 1.5 table 2.9.
pub mod convert {
    pub use crate::api::convert::*;
}

/// Turns the explicit AVX2 forms of the fill kernel off (`false`) or back
/// on, for the whole process, so that tests can check the portable forms
/// give the same images on a machine that has AVX2. Not for applications.
#[doc(hidden)]
pub fn set_simd_kernels(on: bool) {
    raster::SIMD_OFF.store(!on, std::sync::atomic::Ordering::Relaxed);
}
