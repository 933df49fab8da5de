//! Gives libsoftgl.so the soname `libsoftgl.so.0`, so programs linked with
//! `-lsoftgl` record the ABI major version and find the installed
//! `libsoftgl.so.0` symlink (see `make install`), not the unversioned
//! development link.

fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libsoftgl.so.0");
    println!("cargo:rerun-if-changed=build.rs");
}
