//! softgl's C ABI: the gl* entry points of GL 1.5 and Mesa's OSMesa context
//! API, as `libsoftgl.so`/`libsoftgl.a` (and `libOSMesa.so.8`). Thin
//! wrappers only: decode, fetch the current context, call the core. No
//! panic crosses this boundary (see `boundary`).

mod arrays;
mod attrib;
mod boundary;
mod buffers;
mod commands;
mod eval;
mod immediate;
mod index;
mod lighting;
mod lines_points;
mod lists;
mod missing;
mod multitex;
mod osmesa;
mod pixels;
mod polygon;
mod query;
mod select;
mod teximage;
mod texture;
mod types;
