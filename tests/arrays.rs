//! Vertex arrays, buffer objects and the secondary colour through the Rust
//! API (GL 1.5 §2.7–2.9): every draw path gives the image immediate mode
//! gives, the conversions of table 2.9, every error of the reference pages
//! (and that an erroring command changed nothing), buffer mapping and
//! sharing, reads bounded by the memory the arrays were given.

mod common;

use common::{ctx, px, window_coords, Rng};
use softgl::gl::*;
use softgl::*;

const N: usize = 3 * 40;

/// A random lit, coloured triangle soup: positions (x, y, z), normals,
/// colours, secondary colours, fog coordinates.
struct Model {
    pos: Vec<f32>,
    nrm: Vec<f32>,
    col: Vec<f32>,
    sec: Vec<f32>,
}

fn model() -> Model {
    let mut r = Rng(0x1234_5678_9abc_def1);
    let mut m = Model {
        pos: vec![],
        nrm: vec![],
        col: vec![],
        sec: vec![],
    };
    for _ in 0..N {
        m.pos
            .extend([r.f(4.0, 60.0), r.f(4.0, 60.0), r.f(-0.9, 0.9)]);
        let n = [r.f(-1.0, 1.0), r.f(-1.0, 1.0), 1.0];
        m.nrm.extend(n);
        m.col
            .extend([r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), 1.0]);
        m.sec.extend([r.f(0.0, 0.5), r.f(0.0, 0.5), r.f(0.0, 0.5)]);
    }
    m
}

fn scene(gl: &mut Context, lit: bool) {
    window_coords(gl);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    if lit {
        gl.enable(Cap::Lighting).unwrap();
        gl.enable(Cap::Light(0)).unwrap();
        gl.enable(Cap::ColorMaterial).unwrap();
        gl.light(Light(0), LightParam::Position, &[0.3, 0.4, 1.0, 0.0])
            .unwrap();
    } else {
        gl.enable(Cap::ColorSum).unwrap();
    }
}

fn immediate(lit: bool) -> image::RgbaImage {
    let m = model();
    let mut gl = ctx(64, 64);
    scene(&mut gl, lit);
    gl.begin(Primitive::Triangles).unwrap();
    for i in 0..N {
        gl.normal(m.nrm[3 * i], m.nrm[3 * i + 1], m.nrm[3 * i + 2]);
        let c = &m.col[4 * i..4 * i + 4];
        gl.color(c[0], c[1], c[2], c[3]);
        gl.secondary_color(m.sec[3 * i], m.sec[3 * i + 1], m.sec[3 * i + 2]);
        gl.vertex(m.pos[3 * i], m.pos[3 * i + 1], m.pos[3 * i + 2], 1.0);
    }
    gl.end().unwrap();
    gl.read_image()
}

fn set_arrays(gl: &mut Context, m: &Model) {
    gl.vertex_pointer(3, ArrayType::Float, 0, ArrayPointer::floats(&m.pos))
        .unwrap();
    gl.normal_pointer(ArrayType::Float, 0, ArrayPointer::floats(&m.nrm))
        .unwrap();
    gl.color_pointer(4, ArrayType::Float, 0, ArrayPointer::floats(&m.col))
        .unwrap();
    gl.secondary_color_pointer(3, ArrayType::Float, 0, ArrayPointer::floats(&m.sec))
        .unwrap();
    for a in [
        ClientArray::Vertex,
        ClientArray::Normal,
        ClientArray::Color,
        ClientArray::SecondaryColor,
    ] {
        gl.enable_client_state(a).unwrap();
    }
}

fn with_arrays(lit: bool, draw: impl FnOnce(&mut Context)) -> image::RgbaImage {
    let m = model();
    let mut gl = ctx(64, 64);
    scene(&mut gl, lit);
    set_arrays(&mut gl, &m);
    draw(&mut gl);
    assert_eq!(gl.get_error(), None);
    gl.read_image()
}

type Draw<'a> = dyn FnOnce(&mut Context) + 'a;

#[test]
fn every_draw_path_gives_the_immediate_mode_image() {
    for lit in [false, true] {
        let want = immediate(lit);
        let idx: Vec<u32> = (0..N as u32).collect();
        let idx16: Vec<u16> = idx.iter().map(|&i| i as u16).collect();
        let idx8: Vec<u8> = idx.iter().map(|&i| i as u8).collect();
        let paths: Vec<(&str, Box<Draw>)> = vec![
            (
                "glDrawArrays",
                Box::new(|gl| gl.draw_arrays(Primitive::Triangles, 0, N as i32).unwrap()),
            ),
            (
                "glDrawArrays in two runs",
                Box::new(|gl| {
                    gl.multi_draw_arrays(Primitive::Triangles, &[0, 60], &[60, N as i32 - 60])
                        .unwrap()
                }),
            ),
            (
                "glDrawElements (uint)",
                Box::new(|gl| {
                    gl.draw_elements(Primitive::Triangles, Elements::U32(&idx))
                        .unwrap()
                }),
            ),
            (
                "glDrawElements (ushort)",
                Box::new(|gl| {
                    gl.draw_elements(Primitive::Triangles, Elements::U16(&idx16))
                        .unwrap()
                }),
            ),
            (
                "glDrawRangeElements (ubyte)",
                Box::new(|gl| {
                    gl.draw_range_elements(
                        Primitive::Triangles,
                        0,
                        N as u32 - 1,
                        Elements::U8(&idx8),
                    )
                    .unwrap()
                }),
            ),
            (
                "glArrayElement",
                Box::new(|gl| {
                    gl.begin(Primitive::Triangles).unwrap();
                    for i in 0..N as i32 {
                        gl.array_element(i).unwrap();
                    }
                    gl.end().unwrap();
                }),
            ),
            (
                "gather + draw_batch",
                Box::new(|gl| {
                    let mut b = Batch::default();
                    gl.gather_arrays(
                        Indices::Range { first: 0, count: N },
                        GatherMask::ALL,
                        &mut b,
                    )
                    .unwrap();
                    gl.draw_batch(Primitive::Triangles, &b).unwrap();
                }),
            ),
        ];
        for (what, draw) in paths {
            let got = with_arrays(lit, draw);
            assert!(
                got == want,
                "{what} (lit {lit}) differs from immediate mode"
            );
        }
    }
}

/// The model from buffer objects: interleaved vertices in one buffer,
/// indices in an element buffer.
#[test]
fn buffer_objects_give_the_immediate_mode_image() {
    for lit in [false, true] {
        let want = immediate(lit);
        let m = model();
        let mut gl = ctx(64, 64);
        scene(&mut gl, lit);
        let mut inter: Vec<f32> = vec![];
        for i in 0..N {
            inter.extend_from_slice(&m.pos[3 * i..3 * i + 3]);
            inter.extend_from_slice(&m.nrm[3 * i..3 * i + 3]);
            inter.extend_from_slice(&m.col[4 * i..4 * i + 4]);
            inter.extend_from_slice(&m.sec[3 * i..3 * i + 3]);
        }
        let bytes: Vec<u8> = inter.iter().flat_map(|f| f.to_ne_bytes()).collect();
        let names = gl.gen_buffers(2).unwrap();
        gl.bind_buffer(BufferTarget::Array, names[0]).unwrap();
        gl.buffer_data(
            BufferTarget::Array,
            bytes.len() as isize,
            Some(&bytes),
            BufferUsage::StaticDraw,
        )
        .unwrap();
        let stride = 13 * 4;
        let off = |k: usize| ArrayPointer::Offset(4 * k);
        gl.vertex_pointer(3, ArrayType::Float, stride, off(0))
            .unwrap();
        gl.normal_pointer(ArrayType::Float, stride, off(3)).unwrap();
        gl.color_pointer(4, ArrayType::Float, stride, off(6))
            .unwrap();
        gl.secondary_color_pointer(3, ArrayType::Float, stride, off(10))
            .unwrap();
        for a in [
            ClientArray::Vertex,
            ClientArray::Normal,
            ClientArray::Color,
            ClientArray::SecondaryColor,
        ] {
            gl.enable_client_state(a).unwrap();
        }
        gl.bind_buffer(BufferTarget::ElementArray, names[1])
            .unwrap();
        let idx: Vec<u8> = (0..N as u16).flat_map(|i| i.to_ne_bytes()).collect();
        gl.buffer_data(
            BufferTarget::ElementArray,
            idx.len() as isize,
            Some(&idx),
            BufferUsage::StaticDraw,
        )
        .unwrap();
        // Unbinding ARRAY_BUFFER does not change the arrays' bindings.
        gl.bind_buffer(BufferTarget::Array, 0).unwrap();
        let e = Elements::Buffer {
            ty: IndexType::UnsignedShort,
            count: N,
            offset: 0,
        };
        gl.draw_elements(Primitive::Triangles, e).unwrap();
        assert_eq!(gl.get_error(), None);
        assert!(gl.read_image() == want, "buffer objects (lit {lit})");
    }
}

#[test]
fn component_types_convert_as_table_2_9() {
    let mut gl = ctx(8, 8);
    let mut b = Batch::default();
    let all = GatherMask::ALL;
    let one = Indices::Range { first: 0, count: 1 };
    gl.vertex_pointer(
        2,
        ArrayType::Short,
        0,
        ArrayPointer::bytes([3i16, -4].iter().flat_map(|v| v.to_ne_bytes()).collect()),
    )
    .unwrap();
    gl.enable_client_state(ClientArray::Vertex).unwrap();
    gl.enable_client_state(ClientArray::Color).unwrap();
    let cases: Vec<(ArrayType, Vec<u8>, [f32; 3])> = vec![
        (ArrayType::UnsignedByte, vec![255, 0, 51], [1.0, 0.0, 0.2]),
        (
            ArrayType::Byte,
            [-128i8, 127, 0].iter().map(|&v| v as u8).collect(),
            [-1.0, 1.0, 1.0 / 255.0],
        ),
        (
            ArrayType::UnsignedShort,
            [65535u16, 0, 13107]
                .iter()
                .flat_map(|v| v.to_ne_bytes())
                .collect(),
            [1.0, 0.0, 0.2],
        ),
        (
            ArrayType::Short,
            [-32768i16, 32767, 0]
                .iter()
                .flat_map(|v| v.to_ne_bytes())
                .collect(),
            [-1.0, 1.0, 1.0 / 65535.0],
        ),
        (
            ArrayType::UnsignedInt,
            [u32::MAX, 0, 0]
                .iter()
                .flat_map(|v| v.to_ne_bytes())
                .collect(),
            [1.0, 0.0, 0.0],
        ),
        (
            ArrayType::Double,
            [0.25f64, 0.5, 2.0]
                .iter()
                .flat_map(|v| v.to_ne_bytes())
                .collect(),
            [0.25, 0.5, 2.0],
        ),
    ];
    for (ty, data, want) in cases {
        gl.color_pointer(3, ty, 0, ArrayPointer::bytes(data))
            .unwrap();
        gl.gather_arrays(one, all, &mut b).unwrap();
        let c = b.verts[0].color;
        for k in 0..3 {
            assert!(
                (c[k] - want[k]).abs() < 1e-6,
                "{ty:?} component {k}: {} want {}",
                c[k],
                want[k]
            );
        }
        assert_eq!(c[3], 1.0, "{ty:?}: a 3-component colour has alpha 1");
    }
    // Vertex arrays are not normalized; missing z, w are 0, 1.
    assert_eq!(b.verts[0].obj, [3.0, -4.0, 0.0, 1.0]);
    // Disabled arrays gather nothing; the batch says what came from arrays.
    gl.gather_arrays(one, all, &mut b).unwrap();
    assert!(b.secondary.is_empty() && b.fog.is_empty() && b.edge_flags.is_empty());
    assert!(b.tex.iter().all(|t| t.is_empty()));
    assert_eq!(
        b.from_arrays,
        Sourced {
            color: true,
            ..Default::default()
        }
    );
    gl.fog_coord_pointer(ArrayType::Float, 0, ArrayPointer::floats(&[7.0]))
        .unwrap();
    gl.enable_client_state(ClientArray::FogCoord).unwrap();
    gl.client_active_texture(GL_TEXTURE2).unwrap();
    gl.tex_coord_pointer(
        4,
        ArrayType::Int,
        0,
        ArrayPointer::bytes(
            [1i32, 2, 3, 4]
                .iter()
                .flat_map(|v| v.to_ne_bytes())
                .collect(),
        ),
    )
    .unwrap();
    gl.enable_client_state(ClientArray::TexCoord).unwrap();
    gl.edge_flag_pointer(0, ArrayPointer::bytes(vec![0]))
        .unwrap();
    gl.enable_client_state(ClientArray::EdgeFlag).unwrap();
    gl.gather_arrays(one, all, &mut b).unwrap();
    assert_eq!(b.fog, vec![7.0]);
    assert_eq!(b.tex[2], vec![[1.0, 2.0, 3.0, 4.0]]);
    assert_eq!(b.edge_flags, vec![false]);
    assert_eq!(b.from_arrays.tex_units, 1 << 2);
    // A byte normal array is normalized.
    gl.normal_pointer(ArrayType::Byte, 0, ArrayPointer::bytes(vec![127, 0x80, 0]))
        .unwrap();
    gl.enable_client_state(ClientArray::Normal).unwrap();
    gl.gather_arrays(one, all, &mut b).unwrap();
    assert_eq!(b.verts[0].normal, [1.0, -1.0, 1.0 / 255.0]);
}

#[test]
fn pointer_errors_change_nothing() {
    let mut gl = ctx(8, 8);
    let p = || ArrayPointer::floats(&[0.0; 16]);
    let before = gl.get_integers(GL_VERTEX_ARRAY_SIZE).unwrap();
    assert_eq!(
        gl.vertex_pointer(1, ArrayType::Float, 0, p()),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.vertex_pointer(3, ArrayType::UnsignedByte, 0, p()),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.vertex_pointer(3, ArrayType::Float, -1, p()),
        Err(Error::InvalidValue)
    );
    assert_eq!(gl.get_integers(GL_VERTEX_ARRAY_SIZE).unwrap(), before);
    assert_eq!(gl.get_array_pointer(GL_VERTEX_ARRAY_POINTER), Ok(0));
    assert_eq!(
        gl.normal_pointer(ArrayType::UnsignedByte, 0, p()),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.color_pointer(2, ArrayType::Float, 0, p()),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.secondary_color_pointer(4, ArrayType::Float, 0, p()),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.index_pointer(ArrayType::Byte, 0, p()),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.fog_coord_pointer(ArrayType::Short, 0, p()),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        gl.tex_coord_pointer(0, ArrayType::Float, 0, p()),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.tex_coord_pointer(2, ArrayType::UnsignedShort, 0, p()),
        Err(Error::InvalidEnum)
    );
    assert_eq!(gl.edge_flag_pointer(-2, p()), Err(Error::InvalidValue));
    assert_eq!(
        gl.interleaved_arrays(InterleavedFormat::V3f, -1, p()),
        Err(Error::InvalidValue)
    );
    assert_eq!(gl.get_array_pointer(0x1234), Err(Error::InvalidEnum));
    for v in [GL_LIGHTING, 0x1234, GL_VERTEX_ARRAY_POINTER] {
        assert_eq!(ClientArray::try_from(v), Err(Error::InvalidEnum));
    }
    assert_eq!(ArrayType::try_from(GL_BITMAP), Err(Error::InvalidEnum));
    assert_eq!(IndexType::try_from(GL_INT), Err(Error::InvalidEnum));
    assert_eq!(
        InterleavedFormat::try_from(GL_RGBA),
        Err(Error::InvalidEnum)
    );
    for a in [
        GL_VERTEX_ARRAY_SIZE,
        GL_COLOR_ARRAY_SIZE,
        GL_NORMAL_ARRAY_TYPE,
        GL_FOG_COORD_ARRAY_TYPE,
        GL_EDGE_FLAG_ARRAY_STRIDE,
    ] {
        gl.get_integers(a).unwrap();
    }
    // Nothing was enabled by any of it.
    assert!(!gl.is_enabled_raw(GL_VERTEX_ARRAY).unwrap());
}

#[test]
fn draw_errors() {
    let mut gl = ctx(8, 8);
    assert_eq!(
        gl.draw_arrays(Primitive::Triangles, 0, -1),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.draw_arrays(Primitive::Triangles, -1, 3),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.draw_range_elements(Primitive::Triangles, 3, 2, Elements::U32(&[2])),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.multi_draw_arrays(Primitive::Points, &[0, 1], &[1, -1]),
        Err(Error::InvalidValue)
    );
    assert_eq!(gl.array_element(-1), Err(Error::InvalidValue));
    // Element buffer indices without an element buffer.
    let e = Elements::Buffer {
        ty: IndexType::UnsignedInt,
        count: 3,
        offset: 0,
    };
    assert_eq!(
        gl.draw_elements(Primitive::Triangles, e),
        Err(Error::InvalidOperation)
    );
    gl.begin(Primitive::Points).unwrap();
    // Client state is not allowed between glBegin and glEnd either.
    assert_eq!(
        gl.enable_client_state(ClientArray::Vertex),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.vertex_pointer(2, ArrayType::Float, 0, ArrayPointer::Offset(0)),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.interleaved_arrays(InterleavedFormat::V2f, 0, ArrayPointer::Offset(0)),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.get_pointer(GL_VERTEX_ARRAY_POINTER),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.array_element(0), Ok(()), "legal inside");
    assert_eq!(
        gl.draw_arrays(Primitive::Points, 0, 1),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.draw_elements(Primitive::Points, Elements::U8(&[0])),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.multi_draw_elements(Primitive::Points, &[Elements::U8(&[0])]),
        Err(Error::InvalidOperation)
    );
    gl.end().unwrap();
    // No vertex array: nothing drawn, no error.
    assert_eq!(gl.draw_arrays(Primitive::Points, 0, 100), Ok(()));
}

/// Reads stay inside the memory an array was given: an index past its end
/// is GL_INVALID_OPERATION and draws nothing.
#[test]
fn reads_are_bounded_by_the_array_memory() {
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    gl.vertex_pointer(
        2,
        ArrayType::Float,
        0,
        ArrayPointer::floats(&[1.0, 1.0, 15.0, 1.0, 8.0, 15.0]),
    )
    .unwrap();
    gl.enable_client_state(ClientArray::Vertex).unwrap();
    assert_eq!(
        gl.draw_arrays(Primitive::Triangles, 1, 3),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.draw_elements(Primitive::Triangles, Elements::U32(&[0, 1, 3])),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.draw_arrays(Primitive::Triangles, usize::MAX as i32, 3),
        Err(Error::InvalidValue)
    );
    assert_eq!(px(&gl.read_image(), 8, 6), [0, 0, 0, 0], "nothing drawn");
    // A NULL pointer with no buffer bound: nothing to read.
    gl.color_pointer(4, ArrayType::Float, 0, ArrayPointer::Offset(0))
        .unwrap();
    gl.enable_client_state(ClientArray::Color).unwrap();
    assert_eq!(
        gl.draw_arrays(Primitive::Triangles, 0, 3),
        Err(Error::InvalidOperation)
    );
    gl.disable_client_state(ClientArray::Color).unwrap();
    gl.draw_arrays(Primitive::Triangles, 0, 3).unwrap();
    assert_eq!(px(&gl.read_image(), 8, 6), [255, 255, 255, 255]);
    // A buffer store shorter than the draw needs.
    let b = gl.gen_buffers(1).unwrap()[0];
    gl.bind_buffer(BufferTarget::Array, b).unwrap();
    gl.buffer_data(BufferTarget::Array, 16, None, BufferUsage::StreamDraw)
        .unwrap();
    gl.vertex_pointer(2, ArrayType::Float, 0, ArrayPointer::Offset(0))
        .unwrap();
    assert_eq!(
        gl.draw_arrays(Primitive::Triangles, 0, 3),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.draw_arrays(Primitive::Points, 0, 2), Ok(()));
    // A large draw (drawn in chunks) whose last vertex is outside the
    // memory: the error is the whole draw's, and nothing is drawn.
    gl.bind_buffer(BufferTarget::Array, 0).unwrap();
    let tris: Vec<f32> = (0..10_000)
        .flat_map(|_| [1.0, 1.0, 15.0, 1.0, 8.0, 15.0])
        .collect();
    gl.vertex_pointer(2, ArrayType::Float, 0, ArrayPointer::floats(&tris))
        .unwrap();
    gl.color(1.0, 0.0, 0.0, 1.0);
    assert_eq!(
        gl.draw_arrays(Primitive::Triangles, 0, 30_001),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        px(&gl.read_image(), 8, 6),
        [255, 255, 255, 255],
        "nothing drawn"
    );
    gl.draw_arrays(Primitive::Triangles, 0, 30_000).unwrap();
    assert_eq!(px(&gl.read_image(), 8, 6), [255, 0, 0, 255]);
}

#[test]
fn client_state_queries() {
    let mut gl = ctx(8, 8);
    assert_eq!(gl.get_integers(GL_VERTEX_ARRAY_SIZE).unwrap(), vec![4]);
    assert_eq!(
        gl.get_integers(GL_VERTEX_ARRAY_TYPE).unwrap(),
        vec![GL_FLOAT as i32]
    );
    assert_eq!(
        gl.get_integers(GL_SECONDARY_COLOR_ARRAY_SIZE).unwrap(),
        vec![3]
    );
    assert_eq!(
        gl.get_integers(GL_MAX_ELEMENTS_VERTICES).unwrap(),
        vec![3000]
    );
    assert_eq!(
        gl.get_integers(GL_MAX_ELEMENTS_INDICES).unwrap(),
        vec![3000]
    );
    gl.tex_coord_pointer(3, ArrayType::Short, 6, ArrayPointer::Offset(0))
        .unwrap();
    gl.client_active_texture(GL_TEXTURE3).unwrap();
    gl.enable_client_state(ClientArray::TexCoord).unwrap();
    assert!(gl.is_enabled_raw(GL_TEXTURE_COORD_ARRAY).unwrap());
    assert_eq!(
        gl.get_integers(GL_TEXTURE_COORD_ARRAY_SIZE).unwrap(),
        vec![4]
    );
    gl.client_active_texture(GL_TEXTURE0).unwrap();
    assert!(!gl.is_enabled_raw(GL_TEXTURE_COORD_ARRAY).unwrap());
    assert!(!gl.get_booleans(GL_TEXTURE_COORD_ARRAY).unwrap()[0]);
    assert_eq!(
        gl.get_integers(GL_TEXTURE_COORD_ARRAY_SIZE).unwrap(),
        vec![3]
    );
    assert_eq!(
        gl.get_integers(GL_TEXTURE_COORD_ARRAY_TYPE).unwrap(),
        vec![GL_SHORT as i32]
    );
    assert_eq!(
        gl.get_integers(GL_TEXTURE_COORD_ARRAY_STRIDE).unwrap(),
        vec![6]
    );
    // glInterleavedArrays, table 2.5.
    gl.interleaved_arrays(
        InterleavedFormat::T4fC4fN3fV4f,
        0,
        ArrayPointer::Offset(1000),
    )
    .unwrap();
    assert_eq!(gl.get_integers(GL_VERTEX_ARRAY_STRIDE).unwrap(), vec![60]);
    assert_eq!(gl.get_integers(GL_VERTEX_ARRAY_SIZE).unwrap(), vec![4]);
    assert_eq!(
        gl.get_array_pointer(GL_TEXTURE_COORD_ARRAY_POINTER),
        Ok(1000)
    );
    assert_eq!(gl.get_array_pointer(GL_COLOR_ARRAY_POINTER), Ok(1016));
    assert_eq!(gl.get_array_pointer(GL_NORMAL_ARRAY_POINTER), Ok(1032));
    assert_eq!(gl.get_array_pointer(GL_VERTEX_ARRAY_POINTER), Ok(1044));
    for a in [
        GL_VERTEX_ARRAY,
        GL_COLOR_ARRAY,
        GL_NORMAL_ARRAY,
        GL_TEXTURE_COORD_ARRAY,
    ] {
        assert!(gl.is_enabled_raw(a).unwrap(), "{a:#x}");
    }
    gl.interleaved_arrays(InterleavedFormat::C4ubV2f, 0, ArrayPointer::Offset(0))
        .unwrap();
    assert_eq!(gl.get_integers(GL_VERTEX_ARRAY_STRIDE).unwrap(), vec![12]);
    assert_eq!(
        gl.get_integers(GL_COLOR_ARRAY_TYPE).unwrap(),
        vec![GL_UNSIGNED_BYTE as i32]
    );
    assert!(!gl.is_enabled_raw(GL_NORMAL_ARRAY).unwrap());
    assert!(!gl.is_enabled_raw(GL_TEXTURE_COORD_ARRAY).unwrap());
}

#[test]
fn buffer_objects_errors_and_state() {
    let mut gl = ctx(8, 8);
    assert_eq!(gl.gen_buffers(-1), Err(Error::InvalidValue));
    let names = gl.gen_buffers(2).unwrap();
    assert!(!gl.is_buffer(names[0]).unwrap());
    let t = BufferTarget::Array;
    assert_eq!(
        gl.buffer_data(t, 4, None, BufferUsage::StaticDraw),
        Err(Error::InvalidOperation),
        "buffer 0 bound"
    );
    assert_eq!(
        gl.get_buffer_parameter(t, BufferParam::Size),
        Err(Error::InvalidOperation)
    );
    gl.bind_buffer(t, names[0]).unwrap();
    assert!(gl.is_buffer(names[0]).unwrap());
    assert_eq!(
        gl.buffer_data(t, -1, None, BufferUsage::StaticDraw),
        Err(Error::InvalidValue)
    );
    assert_eq!(
        gl.buffer_data(t, 8, Some(&[1, 2]), BufferUsage::StaticDraw),
        Err(Error::InvalidValue),
        "data shorter than size"
    );
    assert_eq!(gl.get_buffer_parameter(t, BufferParam::Size), Ok(0));
    gl.buffer_data(t, 4, Some(&[1, 2, 3, 4]), BufferUsage::DynamicRead)
        .unwrap();
    assert_eq!(
        gl.get_buffer_parameter(t, BufferParam::Usage),
        Ok(GL_DYNAMIC_READ as i32)
    );
    assert_eq!(gl.buffer_sub_data(t, 3, &[0, 0]), Err(Error::InvalidValue));
    assert_eq!(gl.buffer_sub_data(t, -1, &[0]), Err(Error::InvalidValue));
    assert_eq!(gl.get_buffer_sub_data(t, 2, 3), Err(Error::InvalidValue));
    assert_eq!(gl.get_buffer_sub_data(t, 0, -1), Err(Error::InvalidValue));
    gl.buffer_sub_data(t, 1, &[9]).unwrap();
    assert_eq!(gl.get_buffer_sub_data(t, 0, 4).unwrap(), vec![1, 9, 3, 4]);
    assert_eq!(
        gl.get_buffer_pointer(t, GL_BUFFER_MAP_POINTER),
        Ok(std::ptr::null_mut())
    );
    assert_eq!(
        gl.get_buffer_pointer(t, GL_BUFFER_SIZE),
        Err(Error::InvalidEnum)
    );
    assert_eq!(gl.unmap_buffer(t), Err(Error::InvalidOperation));

    let p = gl.map_buffer(t, BufferAccess::ReadWrite).unwrap();
    assert!(!p.is_null());
    assert_eq!(gl.get_buffer_pointer(t, GL_BUFFER_MAP_POINTER), Ok(p));
    assert_eq!(gl.get_buffer_parameter(t, BufferParam::Mapped), Ok(1));
    assert_eq!(
        gl.map_buffer(t, BufferAccess::ReadOnly),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.buffer_sub_data(t, 0, &[0]), Err(Error::InvalidOperation));
    assert_eq!(
        gl.get_buffer_sub_data(t, 0, 1),
        Err(Error::InvalidOperation)
    );
    gl.with_mapped_buffer(t, |b| b[0] = 77).unwrap();
    // Drawing from a mapped buffer (§2.9.1).
    gl.vertex_pointer(2, ArrayType::Float, 0, ArrayPointer::Offset(0))
        .unwrap();
    gl.enable_client_state(ClientArray::Vertex).unwrap();
    assert_eq!(
        gl.draw_arrays(Primitive::Points, 0, 0),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.unmap_buffer(t), Ok(true));
    assert_eq!(
        gl.with_mapped_buffer(t, |_| ()),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.get_buffer_sub_data(t, 0, 1).unwrap(), vec![77]);
    // READ_ONLY: writes through the mapping are discarded.
    gl.map_buffer(t, BufferAccess::ReadOnly).unwrap();
    gl.with_mapped_buffer(t, |b| b[0] = 5).unwrap();
    gl.unmap_buffer(t).unwrap();
    assert_eq!(gl.get_buffer_sub_data(t, 0, 1).unwrap(), vec![77]);

    // glDeleteBuffers resets every binding of the object.
    gl.bind_buffer(BufferTarget::ElementArray, names[0])
        .unwrap();
    gl.delete_buffers(&[0, names[0], 12345]).unwrap();
    assert!(!gl.is_buffer(names[0]).unwrap());
    for p in [
        GL_ARRAY_BUFFER_BINDING,
        GL_ELEMENT_ARRAY_BUFFER_BINDING,
        GL_VERTEX_ARRAY_BUFFER_BINDING,
    ] {
        assert_eq!(gl.get_integers(p).unwrap(), vec![0], "{p:#x}");
    }
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.gen_buffers(1), Err(Error::InvalidOperation));
    assert_eq!(gl.bind_buffer(t, names[1]), Err(Error::InvalidOperation));
    assert_eq!(gl.delete_buffers(&names), Err(Error::InvalidOperation));
    assert_eq!(gl.is_buffer(names[1]), Err(Error::InvalidOperation));
    gl.end().unwrap();
    assert!(!gl.is_buffer(names[1]).unwrap(), "never bound");
    for v in [GL_TEXTURE_2D, 0x88EB] {
        assert_eq!(BufferTarget::try_from(v), Err(Error::InvalidEnum));
    }
    assert_eq!(BufferUsage::try_from(0x1234), Err(Error::InvalidEnum));
    assert_eq!(
        BufferAccess::try_from(GL_READ_BUFFER),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        BufferParam::try_from(GL_BUFFER_MAP_POINTER),
        Err(Error::InvalidEnum)
    );
}

#[test]
fn buffers_are_shared_by_a_share_list() {
    let mut a = ctx(8, 8);
    let name = a.gen_buffers(1).unwrap()[0];
    a.bind_buffer(BufferTarget::Array, name).unwrap();
    a.buffer_data(
        BufferTarget::Array,
        3,
        Some(&[7, 8, 9]),
        BufferUsage::StaticDraw,
    )
    .unwrap();
    let mut b = Context::builder(8, 8).share_with(&a).build().unwrap();
    assert!(b.is_buffer(name).unwrap());
    b.bind_buffer(BufferTarget::Array, name).unwrap();
    assert_eq!(
        b.get_buffer_sub_data(BufferTarget::Array, 0, 3).unwrap(),
        vec![7, 8, 9]
    );
    // A name generated in one is not generated again in the other.
    assert_ne!(b.gen_buffers(1).unwrap()[0], name);
    // Deleted in `a`: `b`'s binding still holds the object (§2.9).
    a.delete_buffers(&[name]).unwrap();
    assert!(!b.is_buffer(name).unwrap());
    assert_eq!(
        b.get_integers(GL_ARRAY_BUFFER_BINDING).unwrap(),
        vec![name as i32]
    );
    assert_eq!(
        b.get_buffer_sub_data(BufferTarget::Array, 0, 3).unwrap(),
        vec![7, 8, 9]
    );
    let c = ctx(8, 8);
    assert!(!c.is_buffer(name).unwrap());
}

#[test]
fn draws_leave_current_values_and_array_element_sets_them() {
    let mut gl = ctx(8, 8);
    gl.vertex_pointer(2, ArrayType::Float, 0, ArrayPointer::floats(&[0.0; 6]))
        .unwrap();
    gl.color_pointer(
        3,
        ArrayType::UnsignedByte,
        0,
        ArrayPointer::bytes(vec![255, 0, 0, 0, 255, 0, 0, 0, 255]),
    )
    .unwrap();
    gl.enable_client_state(ClientArray::Vertex).unwrap();
    gl.enable_client_state(ClientArray::Color).unwrap();
    gl.color(0.5, 0.5, 0.5, 0.5);
    gl.draw_arrays(Primitive::Triangles, 0, 3).unwrap();
    assert_eq!(gl.current_color(), [0.5; 4], "as in Mesa");
    gl.array_element(1).unwrap();
    assert_eq!(gl.current_color(), [0.0, 1.0, 0.0, 1.0]);
    gl.fog_coord_pointer(
        ArrayType::Double,
        0,
        ArrayPointer::bytes(3.5f64.to_ne_bytes().to_vec()),
    )
    .unwrap();
    gl.enable_client_state(ClientArray::FogCoord).unwrap();
    gl.array_element(0).unwrap();
    assert_eq!(gl.get_floats(GL_CURRENT_FOG_COORD).unwrap(), vec![3.5]);
}

#[test]
fn color_sum_adds_the_secondary_colour_without_lighting() {
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    let quad = |gl: &mut Context| {
        gl.color(0.2, 0.2, 0.2, 1.0);
        gl.secondary_color(0.6, 0.0, 0.4);
        gl.rect(0.0, 0.0, 16.0, 16.0).unwrap();
        px(&gl.read_image(), 8, 8)
    };
    assert_eq!(quad(&mut gl), [51, 51, 51, 255], "COLOR_SUM off");
    gl.enable(Cap::ColorSum).unwrap();
    assert!(gl.is_enabled(Cap::ColorSum));
    assert_eq!(quad(&mut gl), [204, 51, 153, 255], "COLOR_SUM on");
    assert_eq!(
        gl.get_floats(GL_CURRENT_SECONDARY_COLOR).unwrap(),
        vec![0.6, 0.0, 0.4, 1.0]
    );
    // Lighting on (single colour): the lit secondary colour is 0.
    gl.enable(Cap::Lighting).unwrap();
    gl.light_model(LightModelParam::Ambient, &[1.0, 1.0, 1.0, 1.0])
        .unwrap();
    let lit = quad(&mut gl);
    gl.disable(Cap::ColorSum).unwrap();
    assert_eq!(
        quad(&mut gl),
        lit,
        "the current secondary colour is unused when lit"
    );
}

/// A batch gathered now and drawn later (display lists) takes the current
/// values of the attributes whose arrays were disabled at the time it is
/// drawn, and keeps those that came from arrays (§2.8).
#[test]
fn a_batch_drawn_later_takes_current_values_of_disabled_arrays() {
    let draw = |red_array: bool, later: [f32; 4]| {
        let mut gl = ctx(16, 16);
        window_coords(&mut gl);
        gl.vertex_pointer(
            2,
            ArrayType::Float,
            0,
            ArrayPointer::floats(&[0.0, 0.0, 16.0, 0.0, 0.0, 16.0, 16.0, 16.0]),
        )
        .unwrap();
        gl.enable_client_state(ClientArray::Vertex).unwrap();
        if red_array {
            gl.color_pointer(
                3,
                ArrayType::UnsignedByte,
                0,
                ArrayPointer::bytes([255, 0, 0].repeat(4)),
            )
            .unwrap();
            gl.enable_client_state(ClientArray::Color).unwrap();
        }
        gl.color(0.0, 0.0, 1.0, 1.0);
        let mut b = Batch::default();
        gl.gather_arrays(
            Indices::Range { first: 0, count: 4 },
            GatherMask::ALL,
            &mut b,
        )
        .unwrap();
        gl.color(later[0], later[1], later[2], later[3]);
        gl.draw_batch(Primitive::TriangleStrip, &b).unwrap();
        px(&gl.read_image(), 8, 8)
    };
    assert_eq!(draw(false, [0.0, 1.0, 0.0, 1.0]), [0, 255, 0, 255]);
    assert_eq!(draw(true, [0.0, 1.0, 0.0, 1.0]), [255, 0, 0, 255]);
}

/// Display lists dereference the arrays when the draw is compiled (§5.4):
/// the list keeps drawing the data of compile time; glArrayElement
/// compiles its attribute calls; client state and buffer commands are not
/// compiled but executed at once.
#[test]
fn display_lists_capture_array_data_at_compile_time() {
    let mut gl = ctx(16, 16);
    window_coords(&mut gl);
    let quad = [0.0, 0.0, 16.0, 0.0, 0.0, 16.0, 16.0, 16.0];
    gl.vertex_pointer(2, ArrayType::Float, 0, ArrayPointer::floats(&quad))
        .unwrap();
    gl.color_pointer(
        3,
        ArrayType::UnsignedByte,
        0,
        ArrayPointer::bytes([0, 0, 255].repeat(4)),
    )
    .unwrap();
    gl.new_list(1, ListMode::Compile).unwrap();
    // Executed now, not compiled.
    gl.enable_client_state(ClientArray::Vertex).unwrap();
    gl.enable_client_state(ClientArray::Color).unwrap();
    gl.draw_arrays(Primitive::TriangleStrip, 0, 4).unwrap();
    gl.draw_arrays(Primitive::Points, 0, -1).unwrap(); // raised at execution
    gl.end_list().unwrap();
    assert!(gl.is_enabled_raw(GL_COLOR_ARRAY).unwrap());
    assert_eq!(px(&gl.read_image(), 8, 8), [0, 0, 0, 0], "compiled only");
    // New data after compilation does not change the list.
    gl.color_pointer(
        3,
        ArrayType::UnsignedByte,
        0,
        ArrayPointer::bytes([255, 0, 0].repeat(4)),
    )
    .unwrap();
    gl.call_list(1).unwrap();
    assert_eq!(gl.get_error(), Some(Error::InvalidValue));
    assert_eq!(px(&gl.read_image(), 8, 8), [0, 0, 255, 255]);
    // glArrayElement in a list: the element's attributes of compile time.
    gl.new_list(2, ListMode::Compile).unwrap();
    gl.begin(Primitive::TriangleStrip).unwrap();
    for i in 0..4 {
        gl.array_element(i).unwrap();
    }
    gl.end().unwrap();
    gl.end_list().unwrap();
    gl.disable_client_state(ClientArray::Color).unwrap();
    gl.color(0.0, 1.0, 0.0, 1.0);
    gl.call_list(2).unwrap();
    assert_eq!(px(&gl.read_image(), 8, 8), [255, 0, 0, 255]);
    assert_eq!(
        gl.current_color(),
        [1.0, 0.0, 0.0, 1.0],
        "the last element's colour is current"
    );
    // glDrawElements from an element buffer, compiled; the buffer is
    // deleted afterwards, the list still draws.
    let b = gl.gen_buffers(1).unwrap()[0];
    gl.bind_buffer(BufferTarget::ElementArray, b).unwrap();
    let idx: Vec<u8> = [0u32, 1, 2, 3]
        .iter()
        .flat_map(|i| i.to_ne_bytes())
        .collect();
    gl.buffer_data(
        BufferTarget::ElementArray,
        16,
        Some(&idx),
        BufferUsage::StaticDraw,
    )
    .unwrap();
    gl.color(1.0, 1.0, 0.0, 1.0);
    gl.new_list(3, ListMode::Compile).unwrap();
    gl.draw_elements(
        Primitive::TriangleStrip,
        Elements::Buffer {
            ty: IndexType::UnsignedInt,
            count: 4,
            offset: 0,
        },
    )
    .unwrap();
    gl.end_list().unwrap();
    gl.delete_buffers(&[b]).unwrap();
    gl.color(0.0, 1.0, 1.0, 1.0);
    gl.call_list(3).unwrap();
    assert_eq!(gl.get_error(), None);
    // The colour array was disabled: the current colour at execution.
    assert_eq!(px(&gl.read_image(), 8, 8), [0, 255, 255, 255]);
}

/// Polygon mode LINE takes the per-vertex edge flags from the edge flag
/// array (§2.6.2), through glDrawArrays, glDrawElements and
/// glArrayElement alike, as glEdgeFlag does in immediate mode.
#[test]
fn edge_flag_arrays_drive_polygon_mode_line() {
    let quad = [2.0, 2.0, 30.0, 2.0, 30.0, 30.0, 2.0, 30.0];
    let flags = [1u8, 0, 1, 0];
    let setup = |gl: &mut Context| {
        window_coords(gl);
        gl.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
            .unwrap();
    };
    let want = {
        let mut gl = ctx(32, 32);
        setup(&mut gl);
        gl.begin(Primitive::Polygon).unwrap();
        for i in 0..4 {
            gl.edge_flag(flags[i] != 0);
            gl.vertex(quad[2 * i], quad[2 * i + 1], 0.0, 1.0);
        }
        gl.end().unwrap();
        gl.read_image()
    };
    let with = |draw: &dyn Fn(&mut Context)| {
        let mut gl = ctx(32, 32);
        setup(&mut gl);
        gl.vertex_pointer(2, ArrayType::Float, 0, ArrayPointer::floats(&quad))
            .unwrap();
        gl.edge_flag_pointer(0, ArrayPointer::bytes(flags.to_vec()))
            .unwrap();
        gl.enable_client_state(ClientArray::Vertex).unwrap();
        gl.enable_client_state(ClientArray::EdgeFlag).unwrap();
        draw(&mut gl);
        assert_eq!(gl.get_error(), None);
        gl.read_image()
    };
    let arrays = with(&|gl| gl.draw_arrays(Primitive::Polygon, 0, 4).unwrap());
    let elements = with(&|gl| {
        gl.draw_elements(Primitive::Polygon, Elements::U8(&[0, 1, 2, 3]))
            .unwrap()
    });
    let element = with(&|gl| {
        gl.begin(Primitive::Polygon).unwrap();
        for i in 0..4 {
            gl.array_element(i).unwrap();
        }
        gl.end().unwrap();
    });
    // Two of the four edges are drawn: not all, not none.
    let lit = want.pixels().filter(|p| p.0[0] != 0).count();
    assert!(lit > 20 && lit < 100, "{lit} pixels on the edges");
    assert!(arrays == want, "glDrawArrays");
    assert!(elements == want, "glDrawElements");
    assert!(element == want, "glArrayElement");
}

/// A large batch of independent primitives (more vertices than the front
/// end's chunk, partly outside the view volume) gives the same image drawn
/// with glDrawArrays, which transforms and assembles it in chunks, as with
/// glDrawElements over the same vertices, which takes the whole batch at
/// once: lit and unlit, with per-vertex fog coordinates and secondary
/// colours (which the chunks index from their first vertex).
#[test]
fn large_batches_in_chunks_match_whole_batch_draws() {
    const V: usize = 3 * 4001;
    let mut r = Rng(0x0bad_cafe_f00d_1234);
    let (mut pos, mut nrm, mut col, mut sec, mut fog) = (vec![], vec![], vec![], vec![], vec![]);
    for i in 0..V {
        // Small triangles, a tenth of them reaching far out of the window.
        let far = i % 30 < 3;
        let (cx, cy) = if i % 3 == 0 || far {
            (r.f(-20.0, 84.0), r.f(-20.0, 84.0))
        } else {
            let k = pos.len() - 3 * (i % 3);
            (pos[k] + r.f(-6.0, 6.0), pos[k + 1] + r.f(-6.0, 6.0))
        };
        pos.extend([cx, cy, r.f(-1.2, 1.2)]);
        nrm.extend([r.f(-1.0, 1.0), r.f(-1.0, 1.0), 1.0]);
        col.extend([r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.0, 1.0), r.f(0.5, 1.0)]);
        sec.extend([r.f(0.0, 0.5), r.f(0.0, 0.5), r.f(0.0, 0.5)]);
        fog.push(r.f(0.0, 1.0));
    }
    let idx: Vec<u32> = (0..V as u32).collect();
    for lit in [false, true] {
        for mode in [Primitive::Triangles, Primitive::Lines, Primitive::Points] {
            let draw = |elements: bool| {
                let mut gl = ctx(64, 64);
                scene(&mut gl, lit);
                gl.enable(Cap::Blend).unwrap();
                gl.blend_func(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha)
                    .unwrap();
                gl.enable(Cap::Fog).unwrap();
                gl.fog(GL_FOG_MODE, &[GL_LINEAR as f32]).unwrap();
                gl.fog(GL_FOG_COORDINATE_SOURCE, &[GL_FOG_COORDINATE as f32])
                    .unwrap();
                gl.fog(GL_FOG_COLOR, &[0.2, 0.6, 0.9, 1.0]).unwrap();
                gl.vertex_pointer(3, ArrayType::Float, 0, ArrayPointer::floats(&pos))
                    .unwrap();
                gl.normal_pointer(ArrayType::Float, 0, ArrayPointer::floats(&nrm))
                    .unwrap();
                gl.color_pointer(4, ArrayType::Float, 0, ArrayPointer::floats(&col))
                    .unwrap();
                gl.secondary_color_pointer(3, ArrayType::Float, 0, ArrayPointer::floats(&sec))
                    .unwrap();
                gl.fog_coord_pointer(ArrayType::Float, 0, ArrayPointer::floats(&fog))
                    .unwrap();
                for a in [
                    ClientArray::Vertex,
                    ClientArray::Normal,
                    ClientArray::Color,
                    ClientArray::SecondaryColor,
                    ClientArray::FogCoord,
                ] {
                    gl.enable_client_state(a).unwrap();
                }
                if elements {
                    gl.draw_elements(mode, Elements::U32(&idx)).unwrap();
                } else {
                    gl.draw_arrays(mode, 0, V as i32).unwrap();
                }
                assert_eq!(gl.get_error(), None);
                gl.finish().unwrap();
                (gl.read_image().into_raw(), gl.depth_buffer())
            };
            let whole = draw(true);
            let colors: std::collections::HashSet<&[u8]> = whole.0.chunks_exact(4).collect();
            assert!(colors.len() > 100, "{mode:?} lit {lit}: a trivial image");
            assert!(
                draw(false) == whole,
                "{mode:?} lit {lit}: chunked draw differs"
            );
        }
    }
}
