//! Large glBegin/glEnd batches of independent primitives are drawn a
//! chunk at a time while their vertices arrive (`Context::stream_verts`).
//! The image must be the one of the whole batch drawn at glEnd, which is
//! what a batch built into a display list with GL_COMPILE_AND_EXECUTE
//! gets (its vertices are recorded, so they are not streamed); a list
//! replayed with glCallList streams again. All three must agree bit for
//! bit, colour and depth, with one thread and with two (scenes submitted
//! while the batch goes on).

mod common;

use common::Rng;
use softgl::gl::*;
use softgl::*;

const W: u32 = 160;
const H: u32 = 120;

/// How a batch is issued.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Issue {
    Direct,
    CompileAndExecute,
    Replayed,
}

#[derive(Clone, Copy, Debug)]
struct Case {
    mode: Primitive,
    verts: usize,
    flat: bool,
    cull: bool,
    /// A glMaterial inside the batch (lighting off: it changes nothing drawn).
    material: bool,
}

fn draw(gl: &mut Context, case: &Case, seed: u64) {
    let mut rng = Rng(seed);
    gl.begin(case.mode).unwrap();
    for k in 0..case.verts {
        if case.material && k == 5000 {
            gl.material(
                Face::FrontAndBack,
                MaterialParam::Diffuse,
                &[0.1, 0.2, 0.3, 1.0],
            )
            .unwrap();
        }
        gl.color(rng.f(0.0, 1.0), rng.f(0.0, 1.0), rng.f(0.0, 1.0), 1.0);
        // Mostly inside the view volume, some past its sides and its
        // near and far planes: clipped and dropped primitives too.
        let (x, y) = (rng.f(-1.2, 1.2), rng.f(-1.2, 1.2));
        let z = rng.f(-1.1, 1.1);
        gl.vertex(x, y, z, 1.0);
    }
    gl.end().unwrap();
}

fn render(threads: usize, case: &Case, issue: Issue) -> (Vec<u8>, Vec<u32>) {
    let mut gl = Context::builder(W, H)
        .depth_bits(24)
        .threads(threads)
        .build()
        .unwrap();
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    gl.shade_model(if case.flat {
        ShadeModel::Flat
    } else {
        ShadeModel::Smooth
    })
    .unwrap();
    if case.cull {
        gl.enable(Cap::CullFace).unwrap();
    }
    gl.point_size(2.0).unwrap();
    let seed = 11 + case.verts as u64;
    match issue {
        Issue::Direct => draw(&mut gl, case, seed),
        Issue::CompileAndExecute => {
            gl.new_list(1, ListMode::CompileAndExecute).unwrap();
            draw(&mut gl, case, seed);
            gl.end_list().unwrap();
        }
        Issue::Replayed => {
            gl.new_list(1, ListMode::Compile).unwrap();
            draw(&mut gl, case, seed);
            gl.end_list().unwrap();
            gl.call_list(1).unwrap();
        }
    }
    assert_eq!(gl.get_error(), None);
    gl.finish().unwrap();
    (gl.read_image().into_raw(), gl.depth_buffer())
}

#[test]
fn streamed_batches_match_whole_batches() {
    let mut cases = Vec::new();
    for mode in [Primitive::Triangles, Primitive::Lines, Primitive::Points] {
        // Chunks are 3072 vertices: a batch of exactly three, one with a
        // partial last chunk and an incomplete last primitive, one smaller
        // than a chunk.
        for verts in [3 * 3072, 10_001, 2000] {
            cases.push(Case {
                mode,
                verts,
                flat: verts == 10_001,
                cull: mode == Primitive::Triangles && verts == 3 * 3072,
                material: verts == 10_001,
            });
        }
    }
    for case in &cases {
        let want = render(1, case, Issue::CompileAndExecute);
        let colors: std::collections::HashSet<&[u8]> = want.0.chunks_exact(4).collect();
        assert!(colors.len() > 100, "{case:?}: {} colours", colors.len());
        for threads in [1, 2] {
            for issue in [Issue::Direct, Issue::Replayed, Issue::CompileAndExecute] {
                if (threads, issue) == (1, Issue::CompileAndExecute) {
                    continue;
                }
                let got = render(threads, case, issue);
                assert!(
                    got.0 == want.0,
                    "{case:?}: colour differs ({issue:?}, {threads} threads)"
                );
                assert!(
                    got.1 == want.1,
                    "{case:?}: depth differs ({issue:?}, {threads} threads)"
                );
            }
        }
    }
}
