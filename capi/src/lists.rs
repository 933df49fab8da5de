//! Display-list entry points (GL 1.5 §5.4). glNewList, glEndList,
//! glGenLists, glDeleteLists and glIsList execute immediately; glCallList,
//! glCallLists and glListBase are compiled like any other command.
#![allow(non_snake_case)]

use crate::boundary::{run, run_outside_now, run_ret};
use crate::types::*;
use sgl::gl::*;
use sgl::Error;

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    run_outside_now(|c| c.new_list_enum(list, mode))
}

#[no_mangle]
pub extern "C" fn glEndList() {
    run_outside_now(|c| c.end_list())
}

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    run_ret(0, |c| c.gen_lists(range))
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    run_outside_now(|c| c.delete_lists(list, range))
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    run_ret(0, |c| c.is_list(list).map(|b| b as GLboolean))
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    run(|c| c.list_base(base))
}

#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    run(|c| c.call_list(list))
}

/// Bytes per offset of a glCallLists `type`.
fn offset_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return None,
    })
}

/// The offsets of a glCallLists array (§5.4): signed types sign-extend,
/// floats truncate, GL_n_BYTES are big-endian groups of unsigned bytes.
fn decode_offsets(ty: GLenum, bytes: &[u8]) -> Vec<u32> {
    let size = offset_size(ty).unwrap_or(1);
    bytes
        .chunks_exact(size)
        .map(|b| match ty {
            GL_BYTE => b[0] as i8 as i32 as u32,
            GL_UNSIGNED_BYTE => b[0] as u32,
            GL_SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
            GL_UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
            GL_INT | GL_UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            GL_FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i32 as u32,
            _ => b.iter().fold(0u32, |o, &x| (o << 8) | x as u32),
        })
        .collect()
}

/// # Safety
/// `lists` is NULL or points to `n` offsets of type `type`.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, ty: GLenum, lists: *const GLvoid) {
    run(|c| {
        if n < 0 {
            return Err(Error::InvalidValue);
        }
        let size = offset_size(ty).ok_or(Error::InvalidEnum)?;
        if n == 0 || lists.is_null() {
            return Ok(());
        }
        let len = (n as usize).checked_mul(size).ok_or(Error::OutOfMemory)?;
        // SAFETY: the caller passes n offsets of `ty`; non-NULL checked.
        let bytes = unsafe { std::slice::from_raw_parts(lists as *const u8, len) };
        c.call_lists(&decode_offsets(ty, bytes))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_decode_per_type() {
        assert_eq!(decode_offsets(GL_BYTE, &[0xff, 2]), vec![u32::MAX, 2]);
        assert_eq!(decode_offsets(GL_UNSIGNED_BYTE, &[0xff]), vec![255]);
        assert_eq!(decode_offsets(GL_2_BYTES, &[1, 2]), vec![0x102]);
        assert_eq!(decode_offsets(GL_3_BYTES, &[1, 2, 3]), vec![0x10203]);
        assert_eq!(decode_offsets(GL_4_BYTES, &[1, 2, 3, 4]), vec![0x1020304]);
        assert_eq!(
            decode_offsets(GL_FLOAT, &2.9f32.to_ne_bytes()),
            vec![2],
            "floats truncate"
        );
        assert_eq!(
            decode_offsets(GL_SHORT, &(-3i16).to_ne_bytes()),
            vec![(-3i32) as u32]
        );
    }
}
