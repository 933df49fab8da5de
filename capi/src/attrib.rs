//! glPushAttrib/glPopAttrib (compiled into display lists) and
//! glPushClientAttrib/glPopClientAttrib (executed immediately, §5.4).
#![allow(non_snake_case)]

use crate::boundary::{run, run_outside_now};
use crate::types::*;

#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    run(|c| c.push_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    run(|c| c.pop_attrib())
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    run_outside_now(|c| c.push_client_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    run_outside_now(|c| c.pop_client_attrib())
}
