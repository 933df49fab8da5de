//! Texturing (GL 1.5 §3.8): internal formats, texture objects and their
//! completeness, texture environments and functions (§3.8.13), and
//! texture coordinate generation (§2.11.4).
// Being wired into the commands and the rasterizer (issue 4); until then
// parts are unused.
#![allow(dead_code)]

pub mod env;
pub mod format;
pub mod object;
pub mod texgen;
