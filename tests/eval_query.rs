//! Evaluators (GL 1.5 §5.1) and occlusion queries (§4.1.7) through the
//! Rust API: errors change nothing, evaluation is the immediate-mode code
//! the spec says it is, counts are exact and independent of threads/tiles.

mod common;

use common::{assert_same_state, ctx, snapshot};
use softgl::gl::*;
use softgl::*;

const V3: MapKind = MapKind::Vertex3;

fn ortho_unit(gl: &mut Context) {
    gl.matrix_mode(MatrixMode::Projection).unwrap();
    gl.load_identity().unwrap();
    gl.matrix_mode(MatrixMode::Modelview).unwrap();
    gl.load_identity().unwrap();
}

#[test]
fn failing_map_commands_change_nothing() {
    let mut gl = ctx(16, 16);
    let pts = [0.0f32, 0.0, 0.0, 1.0, 1.0, 1.0];
    gl.map1f(V3, 0.0, 1.0, 3, 2, &pts).unwrap();
    gl.map_grid1(4, 0.0, 1.0).unwrap();
    let before = snapshot(&gl);
    let coeff = gl.get_map(MapTarget::Map1(V3), MapQuery::Coeff).unwrap();
    let bad: [(&str, GlResult); 9] = [
        ("u1 = u2", gl.map1f(V3, 1.0, 1.0, 3, 2, &pts)),
        ("stride < k", gl.map1f(V3, 0.0, 1.0, 2, 2, &pts)),
        ("order 0", gl.map1f(V3, 0.0, 1.0, 3, 0, &pts)),
        ("order 31", gl.map1f(V3, 0.0, 1.0, 3, 31, &pts)),
        ("too few points", gl.map1f(V3, 0.0, 1.0, 3, 3, &pts)),
        (
            "v1 = v2",
            gl.map2f(V3, 0.0, 1.0, 3, 1, 2.0, 2.0, 3, 2, &pts),
        ),
        (
            "vstride",
            gl.map2d(V3, 0.0, 1.0, 3, 1, 0.0, 1.0, 1, 2, &[0.0; 6]),
        ),
        ("grid n 0", gl.map_grid1(0, 0.0, 1.0)),
        ("grid nv -1", gl.map_grid2(1, 0.0, 1.0, -1, 0.0, 1.0)),
    ];
    for (what, r) in bad {
        assert_eq!(r, Err(Error::InvalidValue), "{what}");
    }
    assert_eq!(gl.eval_mesh1(MeshMode::Fill, 0, 1), Err(Error::InvalidEnum));
    gl.active_texture(GL_TEXTURE1).unwrap();
    assert_eq!(
        gl.map1f(V3, 0.0, 1.0, 3, 2, &pts),
        Err(Error::InvalidOperation)
    );
    gl.active_texture(GL_TEXTURE0).unwrap();
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(
        gl.map1f(V3, 0.0, 1.0, 3, 2, &pts),
        Err(Error::InvalidOperation)
    );
    assert_eq!(gl.map_grid1(2, 0.0, 1.0), Err(Error::InvalidOperation));
    assert_eq!(
        gl.eval_mesh2(MeshMode::Line, 0, 1, 0, 1),
        Err(Error::InvalidOperation)
    );
    assert_eq!(
        gl.get_map(MapTarget::Map1(V3), MapQuery::Order),
        Err(Error::InvalidOperation)
    );
    gl.eval_coord1(0.5); // legal here
    gl.end().unwrap();
    assert_same_state(&before, &snapshot(&gl), "failed map commands");
    assert_eq!(
        gl.get_map(MapTarget::Map1(V3), MapQuery::Coeff).unwrap(),
        coeff
    );
}

/// glEvalMesh1/2 are the immediate-mode code fragments of §5.1 (with
/// GL_FILL as triangle strips of the same vertices, as Mesa draws it).
#[test]
fn meshes_draw_what_the_code_fragments_draw() {
    let curve = [
        -0.9f32, -0.8, 0.0, -0.2, 1.6, 0.0, 0.4, -1.4, 0.0, 0.9, 0.7, 0.0,
    ];
    let patch: Vec<f32> = (0..3)
        .flat_map(|i| {
            (0..3).flat_map(move |j| {
                let (x, y) = (i as f32 - 1.0, j as f32 - 1.0);
                [0.8 * x + 0.1 * y, 0.8 * y - 0.05 * x * x, 0.3 * x * y]
            })
        })
        .collect();
    let colors = [1.0f32, 0.0, 0.0, 1.0, 0.0, 1.0, 0.5, 1.0];
    let setup = |gl: &mut Context| {
        ortho_unit(gl);
        gl.map1f(V3, 0.0, 1.0, 3, 4, &curve).unwrap();
        gl.map1f(MapKind::Color4, 0.0, 1.0, 4, 2, &colors).unwrap();
        gl.map2f(V3, 0.0, 1.0, 9, 3, 0.0, 1.0, 3, 3, &patch)
            .unwrap();
        gl.map2f(
            MapKind::Color4,
            0.0,
            1.0,
            8,
            2,
            0.0,
            1.0,
            4,
            2,
            &[colors, colors].concat(),
        )
        .unwrap();
        for t in [MapTarget::Map1(V3), MapTarget::Map1(MapKind::Color4)] {
            gl.enable(Cap::Map(t)).unwrap();
        }
        for t in [MapTarget::Map2(V3), MapTarget::Map2(MapKind::Color4)] {
            gl.enable(Cap::Map(t)).unwrap();
        }
        gl.map_grid1(17, 0.0, 1.0).unwrap();
        gl.map_grid2(7, 0.0, 1.0, 5, 0.0, 1.0).unwrap();
    };
    let (mut a, mut b) = (ctx(64, 64), ctx(64, 64));
    setup(&mut a);
    setup(&mut b);
    a.eval_mesh2(MeshMode::Fill, 1, 6, 0, 5).unwrap();
    a.eval_mesh2(MeshMode::Line, 0, 7, 0, 5).unwrap();
    a.eval_mesh1(MeshMode::Line, 2, 17).unwrap();
    a.eval_mesh1(MeshMode::Point, 0, 17).unwrap();
    let (g1, g2) = (
        |i: i32| {
            if i == 17 {
                1.0
            } else {
                i as f32 * (1.0 / 17.0)
            }
        },
        |i: i32, n: i32| {
            if i == n {
                1.0
            } else {
                i as f32 * (1.0 / n as f32)
            }
        },
    );
    for j in 0..5 {
        b.begin(Primitive::TriangleStrip).unwrap();
        for i in 1..=6 {
            b.eval_coord2(g2(i, 7), g2(j, 5));
            b.eval_coord2(g2(i, 7), g2(j + 1, 5));
        }
        b.end().unwrap();
    }
    for j in 0..=5 {
        b.begin(Primitive::LineStrip).unwrap();
        for i in 0..=7 {
            b.eval_point2(i, j);
        }
        b.end().unwrap();
    }
    for i in 0..=7 {
        b.begin(Primitive::LineStrip).unwrap();
        for j in 0..=5 {
            b.eval_coord2(g2(i, 7), g2(j, 5));
        }
        b.end().unwrap();
    }
    b.begin(Primitive::LineStrip).unwrap();
    for i in 2..=17 {
        b.eval_coord1(g1(i));
    }
    b.end().unwrap();
    b.begin(Primitive::Points).unwrap();
    for i in 0..=17 {
        b.eval_point1(i);
    }
    b.end().unwrap();
    let (ia, ib) = (a.read_image(), b.read_image());
    assert!(
        ia.pixels().filter(|p| p.0[3] != 0).count() > 500,
        "something was drawn"
    );
    assert_eq!(ia, ib);
}

/// GL_AUTO_NORMAL lights a patch as the analytic normal given by hand does.
#[test]
fn auto_normal_is_the_analytic_normal() {
    // A tilted plane: p(u, v) = (u − 0.5, v − 0.5, 0.5u) has
    // ∂p/∂u × ∂p/∂v = (1, 0, 0.5) × (0, 1, 0) = (−0.5, 0, 1).
    let plane = [
        -0.5f32, -0.5, 0.0, -0.5, 0.5, 0.0, 0.5, -0.5, 0.5, 0.5, 0.5, 0.5,
    ];
    let n = 1.0 / (0.25f32 + 1.0).sqrt();
    let lit = |gl: &mut Context| {
        ortho_unit(gl);
        gl.enable(Cap::Lighting).unwrap();
        gl.enable(Cap::Light(0)).unwrap();
        gl.light(Light(0), LightParam::Position, &[-1.0, 0.2, 1.0, 0.0])
            .unwrap();
    };
    let mut a = ctx(32, 32);
    lit(&mut a);
    a.map2f(V3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, &plane).unwrap();
    a.enable(Cap::Map(MapTarget::Map2(V3))).unwrap();
    a.enable(Cap::AutoNormal).unwrap();
    a.normal(0.0, 1.0, 0.0);
    a.begin(Primitive::Points).unwrap();
    a.eval_coord2(0.5, 0.5);
    a.end().unwrap();
    assert_eq!(a.get_floats(GL_CURRENT_NORMAL).unwrap(), [0.0, 1.0, 0.0]);
    let mut b = ctx(32, 32);
    lit(&mut b);
    b.normal(-0.5 * n, 0.0, n);
    b.begin(Primitive::Points).unwrap();
    b.vertex(0.0, 0.0, 0.25, 1.0);
    b.end().unwrap();
    let (ia, ib) = (a.read_image(), b.read_image());
    assert_eq!(ia.pixels().filter(|p| p.0 != [0, 0, 0, 0]).count(), 1);
    assert_eq!(ia, ib);
}

fn count_quad_samples(threads: usize, tile: u32) -> (u64, usize) {
    let mut gl = Context::builder(100, 70)
        .threads(threads)
        .tile_size(tile)
        .build()
        .unwrap();
    gl.clear(GL_DEPTH_BUFFER_BIT).unwrap();
    gl.enable(Cap::DepthTest).unwrap();
    ortho_unit(&mut gl);
    gl.color(0.5, 0.5, 0.5, 1.0);
    gl.rect(-0.7, -0.9, 0.1, 0.6).unwrap();
    let q = gl.gen_queries(1).unwrap()[0];
    gl.begin_query(QueryTarget::SamplesPassed, q).unwrap();
    gl.color(1.0, 0.0, 0.0, 1.0);
    // Behind the grey rectangle where they overlap (depth 0.6 > 0.5).
    gl.begin(Primitive::Triangles).unwrap();
    for v in [[-0.95f32, -0.3], [0.93, -0.8], [0.2, 0.97]] {
        gl.vertex(v[0], v[1], 0.2, 1.0);
    }
    gl.end().unwrap();
    gl.end_query(QueryTarget::SamplesPassed).unwrap();
    let n = gl.get_query_object(q, QueryObjectParam::Result).unwrap();
    let red = gl
        .read_image()
        .pixels()
        .filter(|p| p.0 == [255, 0, 0, 255])
        .count();
    (n, red)
}

#[test]
fn counts_are_exact_whatever_the_threads_and_tiles() {
    let (n, red) = count_quad_samples(1, 64);
    assert_eq!(n as usize, red, "the count is the fragments written");
    assert!(n > 1000, "{n} {red}");
    for (t, s) in [(2, 8), (3, 16), (4, 256)] {
        assert_eq!(count_quad_samples(t, s).0, n, "{t} threads, {s}-px tiles");
    }
}

#[test]
fn query_errors() {
    let mut gl = ctx(8, 8);
    let sp = QueryTarget::SamplesPassed;
    let q = gl.gen_queries(2).unwrap();
    assert_eq!(gl.begin_query(sp, 0), Err(Error::InvalidOperation));
    assert_eq!(gl.end_query(sp), Err(Error::InvalidOperation));
    assert_eq!(
        gl.get_query_object(q[0], QueryObjectParam::Result),
        Err(Error::InvalidOperation),
        "generated, not yet a query object"
    );
    gl.begin_query(sp, q[0]).unwrap();
    assert_eq!(gl.begin_query(sp, q[1]), Err(Error::InvalidOperation));
    assert_eq!(gl.get_query(sp, QueryParam::CurrentQuery), Ok(q[0] as i32));
    assert_eq!(
        gl.get_query_object(q[0], QueryObjectParam::ResultAvailable),
        Err(Error::InvalidOperation)
    );
    gl.begin(Primitive::Points).unwrap();
    assert_eq!(gl.end_query(sp), Err(Error::InvalidOperation));
    assert_eq!(gl.is_query(q[0]), Err(Error::InvalidOperation));
    assert_eq!(gl.gen_queries(1), Err(Error::InvalidOperation));
    gl.end().unwrap();
    gl.end_query(sp).unwrap();
    assert_eq!(gl.get_query_object(q[0], QueryObjectParam::Result), Ok(0));
    assert_eq!(gl.get_query(sp, QueryParam::CurrentQuery), Ok(0));
    assert_eq!(
        gl.get_query(sp, QueryParam::CounterBits),
        Ok(QUERY_COUNTER_BITS)
    );
    assert_eq!(
        QueryTarget::try_from(GL_TEXTURE_2D),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        QueryParam::try_from(GL_QUERY_RESULT),
        Err(Error::InvalidEnum)
    );
    assert_eq!(
        QueryObjectParam::try_from(GL_CURRENT_QUERY),
        Err(Error::InvalidEnum)
    );
    gl.delete_queries(&q).unwrap();
    assert_eq!(gl.is_query(q[0]), Ok(false));
}

/// A back-facing triangle under two-sided lighting keeps its texture
/// coordinates: only its colours are the back ones.
#[test]
fn two_sided_lighting_keeps_texture_coordinates() {
    let mut gl = ctx(16, 16);
    ortho_unit(&mut gl);
    let mut img = image::RgbaImage::new(2, 1);
    img.put_pixel(0, 0, image::Rgba([255, 0, 0, 255]));
    img.put_pixel(1, 0, image::Rgba([0, 0, 255, 255]));
    gl.tex_image_from(ImageTarget::Tex(TexTarget::T2D, 0), 0, GL_RGBA, &img)
        .unwrap();
    for p in [GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER] {
        gl.tex_parameter(TexTarget::T2D, p, &[GL_NEAREST as f32])
            .unwrap();
    }
    gl.enable(Cap::Texture(TexTarget::T2D)).unwrap();
    gl.enable(Cap::Lighting).unwrap();
    gl.enable(Cap::Light(0)).unwrap();
    gl.light_model(LightModelParam::TwoSide, &[1.0]).unwrap();
    gl.tex_env(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &[GL_REPLACE as f32])
        .unwrap();
    // Clockwise: back-facing.
    gl.begin(Primitive::Quads).unwrap();
    for (x, y) in [(-1.0f32, -1.0f32), (-1.0, 1.0), (1.0, 1.0), (1.0, -1.0)] {
        gl.tex_coord((x + 1.0) / 2.0, (y + 1.0) / 2.0, 0.0, 1.0);
        gl.vertex(x, y, 0.0, 1.0);
    }
    gl.end().unwrap();
    let im = gl.read_image();
    assert_eq!(im.get_pixel(3, 8).0, [255, 0, 0, 255]);
    assert_eq!(im.get_pixel(12, 8).0, [0, 0, 255, 255]);
}

/// Maps, grids, evaluations and glBegin/EndQuery are compiled into display
/// lists (§5.4): nothing happens at GL_COMPILE time, and calling the list
/// draws and counts what the immediate commands do.
#[test]
fn evaluators_and_queries_in_display_lists() {
    let patch = [
        -0.8f32, -0.8, 0.0, -0.8, 0.8, 0.0, 0.8, -0.8, 0.0, 0.7, 0.9, 0.0,
    ];
    let colors = [1.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0];
    let draw = |gl: &mut Context, q: u32| {
        gl.map2f(V3, 0.0, 1.0, 6, 2, 0.0, 1.0, 3, 2, &patch)
            .unwrap();
        gl.map1f(MapKind::Color4, 0.0, 1.0, 4, 2, &colors).unwrap();
        gl.map1f(V3, 0.0, 1.0, 6, 2, &patch).unwrap();
        gl.map_grid2(4, 0.0, 1.0, 3, 0.0, 1.0).unwrap();
        gl.map_grid1(5, 0.0, 1.0).unwrap();
        gl.begin_query(QueryTarget::SamplesPassed, q).unwrap();
        gl.eval_mesh2(MeshMode::Fill, 0, 4, 0, 3).unwrap();
        gl.end_query(QueryTarget::SamplesPassed).unwrap();
        gl.begin(Primitive::Points).unwrap();
        gl.eval_point2(1, 1);
        gl.eval_coord2(0.9, 0.1);
        gl.end().unwrap();
        gl.eval_mesh1(MeshMode::Point, 0, 5).unwrap();
        gl.eval_coord1(0.5);
    };
    let enable = |gl: &mut Context| {
        ortho_unit(gl);
        gl.color(0.2, 0.9, 0.3, 1.0);
        for t in [
            MapTarget::Map2(V3),
            MapTarget::Map1(V3),
            MapTarget::Map1(MapKind::Color4),
        ] {
            gl.enable(Cap::Map(t)).unwrap();
        }
    };
    let mut a = ctx(40, 40);
    enable(&mut a);
    let qa = a.gen_queries(1).unwrap()[0];
    draw(&mut a, qa);
    let mut b = ctx(40, 40);
    enable(&mut b);
    let qb = b.gen_queries(1).unwrap()[0];
    let list = b.gen_lists(1).unwrap();
    b.new_list(list, ListMode::Compile).unwrap();
    draw(&mut b, qb);
    b.end_list().unwrap();
    assert!(
        b.read_image().pixels().all(|p| p.0 == [0, 0, 0, 0]),
        "nothing drawn while compiling"
    );
    assert_eq!(
        b.is_query(qb),
        Ok(false),
        "glBeginQuery was compiled, not run"
    );
    assert_eq!(
        b.get_map(MapTarget::Map1(V3), MapQuery::Order),
        Ok(vec![1.0])
    );
    b.call_list(list).unwrap();
    assert_eq!(a.read_image(), b.read_image());
    let n = a.get_query_object(qa, QueryObjectParam::Result).unwrap();
    assert!(n > 500);
    assert_eq!(b.get_query_object(qb, QueryObjectParam::Result), Ok(n));
    assert_eq!(
        b.get_map(MapTarget::Map1(V3), MapQuery::Order),
        Ok(vec![2.0])
    );
}

/// GL_EVAL_BIT saves and restores the maps, grids and their enables.
#[test]
fn eval_bit_restores_maps_and_grids() {
    let mut gl = ctx(8, 8);
    gl.map1f(V3, 0.0, 2.0, 3, 2, &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
        .unwrap();
    gl.map_grid2(3, 0.0, 1.0, 4, -1.0, 1.0).unwrap();
    gl.enable(Cap::Map(MapTarget::Map1(V3))).unwrap();
    let before = common::snapshot(&gl);
    let coeff = gl.get_map(MapTarget::Map1(V3), MapQuery::Coeff).unwrap();
    gl.push_attrib(GL_EVAL_BIT).unwrap();
    gl.map1f(V3, 1.0, 3.0, 3, 1, &[7.0, 7.0, 7.0]).unwrap();
    gl.map_grid2(9, 0.0, 2.0, 9, 0.0, 2.0).unwrap();
    gl.disable(Cap::Map(MapTarget::Map1(V3))).unwrap();
    gl.enable(Cap::AutoNormal).unwrap();
    gl.pop_attrib().unwrap();
    assert_same_state(&before, &common::snapshot(&gl), "glPopAttrib(GL_EVAL_BIT)");
    assert_eq!(
        gl.get_map(MapTarget::Map1(V3), MapQuery::Coeff).unwrap(),
        coeff
    );
    // Other groups leave the evaluator state alone.
    gl.push_attrib(GL_ENABLE_BIT).unwrap();
    gl.map_grid1(5, 0.0, 1.0).unwrap();
    gl.enable(Cap::AutoNormal).unwrap();
    gl.pop_attrib().unwrap();
    assert_eq!(gl.get_integers(GL_MAP1_GRID_SEGMENTS).unwrap(), [5]);
    assert!(
        !gl.is_enabled(Cap::AutoNormal),
        "GL_ENABLE_BIT restores the enable"
    );
}
