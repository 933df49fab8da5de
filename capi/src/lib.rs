#[no_mangle]
pub extern "C" fn glFoo() -> u32 { sgl::hello() }
