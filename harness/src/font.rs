//! A small 5×7 bitmap font (with two descender rows) for the labels of the
//! bench's plots: digits, ASCII letters and the punctuation the labels use.
//! Built in so the plot needs no font file or font crate; each glyph is
//! drawn as text art below so it can be read and corrected by eye.

use image::{Rgb, RgbImage};

/// Glyph cell: 5 columns, 7 rows above the baseline and 2 below.
pub const GLYPH_W: u32 = 5;
/// Rows above the baseline (cap height).
pub const GLYPH_ASCENT: u32 = 7;
/// Rows of a glyph including the descender.
pub const GLYPH_H: u32 = 9;
/// Horizontal advance per character, in font pixels (glyph + one column gap).
pub const ADVANCE: u32 = GLYPH_W + 1;

/// The glyph of `c` as rows of `#` (ink) and `.`: 7 rows, or 8–9 when it
/// reaches below the baseline. `None` for characters the font lacks.
pub fn glyph(c: char) -> Option<&'static [&'static str]> {
    Some(match c {
        ' ' => &[
            ".....", ".....", ".....", ".....", ".....", ".....", ".....",
        ],
        '0' => &[
            ".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###.",
        ],
        '1' => &[
            "..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###.",
        ],
        '2' => &[
            ".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####",
        ],
        '3' => &[
            "#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###.",
        ],
        '4' => &[
            "...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#.",
        ],
        '5' => &[
            "#####", "#....", "####.", "....#", "....#", "#...#", ".###.",
        ],
        '6' => &[
            "..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###.",
        ],
        '7' => &[
            "#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#...",
        ],
        '8' => &[
            ".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###.",
        ],
        '9' => &[
            ".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##..",
        ],
        'A' => &[
            ".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#",
        ],
        'B' => &[
            "####.", "#...#", "#...#", "####.", "#...#", "#...#", "####.",
        ],
        'C' => &[
            ".###.", "#...#", "#....", "#....", "#....", "#...#", ".###.",
        ],
        'D' => &[
            "###..", "#..#.", "#...#", "#...#", "#...#", "#..#.", "###..",
        ],
        'E' => &[
            "#####", "#....", "#....", "####.", "#....", "#....", "#####",
        ],
        'F' => &[
            "#####", "#....", "#....", "####.", "#....", "#....", "#....",
        ],
        'G' => &[
            ".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####",
        ],
        'H' => &[
            "#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#",
        ],
        'I' => &[
            ".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###.",
        ],
        'J' => &[
            "..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##..",
        ],
        'K' => &[
            "#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#",
        ],
        'L' => &[
            "#....", "#....", "#....", "#....", "#....", "#....", "#####",
        ],
        'M' => &[
            "#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#",
        ],
        'N' => &[
            "#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#",
        ],
        'O' => &[
            ".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###.",
        ],
        'P' => &[
            "####.", "#...#", "#...#", "####.", "#....", "#....", "#....",
        ],
        'Q' => &[
            ".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#",
        ],
        'R' => &[
            "####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#",
        ],
        'S' => &[
            ".####", "#....", "#....", ".###.", "....#", "....#", "####.",
        ],
        'T' => &[
            "#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..",
        ],
        'U' => &[
            "#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###.",
        ],
        'V' => &[
            "#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#..",
        ],
        'W' => &[
            "#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#.",
        ],
        'X' => &[
            "#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#",
        ],
        'Y' => &[
            "#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#..",
        ],
        'Z' => &[
            "#####", "....#", "...#.", "..#..", ".#...", "#....", "#####",
        ],
        'a' => &[
            ".....", ".....", ".###.", "....#", ".####", "#...#", ".####",
        ],
        'b' => &[
            "#....", "#....", "#.##.", "##..#", "#...#", "#...#", "####.",
        ],
        'c' => &[
            ".....", ".....", ".###.", "#....", "#....", "#...#", ".###.",
        ],
        'd' => &[
            "....#", "....#", ".##.#", "#..##", "#...#", "#...#", ".####",
        ],
        'e' => &[
            ".....", ".....", ".###.", "#...#", "#####", "#....", ".###.",
        ],
        'f' => &[
            "..##.", ".#..#", ".#...", "###..", ".#...", ".#...", ".#...",
        ],
        'g' => &[
            ".....", ".....", ".####", "#...#", "#...#", "#...#", ".####", "....#", ".###.",
        ],
        'h' => &[
            "#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#",
        ],
        'i' => &[
            "..#..", ".....", ".##..", "..#..", "..#..", "..#..", ".###.",
        ],
        'j' => &[
            "...#.", ".....", "..##.", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##..",
        ],
        'k' => &[
            "#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#.",
        ],
        'l' => &[
            ".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###.",
        ],
        'm' => &[
            ".....", ".....", "##.#.", "#.#.#", "#.#.#", "#.#.#", "#.#.#",
        ],
        'n' => &[
            ".....", ".....", "#.##.", "##..#", "#...#", "#...#", "#...#",
        ],
        'o' => &[
            ".....", ".....", ".###.", "#...#", "#...#", "#...#", ".###.",
        ],
        'p' => &[
            ".....", ".....", "####.", "#...#", "#...#", "#...#", "####.", "#....", "#....",
        ],
        'q' => &[
            ".....", ".....", ".####", "#...#", "#...#", "#...#", ".####", "....#", "....#",
        ],
        'r' => &[
            ".....", ".....", "#.##.", "##..#", "#....", "#....", "#....",
        ],
        's' => &[
            ".....", ".....", ".####", "#....", ".###.", "....#", "####.",
        ],
        't' => &[
            ".#...", ".#...", "###..", ".#...", ".#...", ".#..#", "..##.",
        ],
        'u' => &[
            ".....", ".....", "#...#", "#...#", "#...#", "#..##", ".##.#",
        ],
        'v' => &[
            ".....", ".....", "#...#", "#...#", "#...#", ".#.#.", "..#..",
        ],
        'w' => &[
            ".....", ".....", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#.",
        ],
        'x' => &[
            ".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#",
        ],
        'y' => &[
            ".....", ".....", "#...#", "#...#", "#...#", "#...#", ".####", "....#", ".###.",
        ],
        'z' => &[
            ".....", ".....", "#####", "...#.", "..#..", ".#...", "#####",
        ],
        '.' => &[
            ".....", ".....", ".....", ".....", ".....", ".##..", ".##..",
        ],
        ',' => &[
            ".....", ".....", ".....", ".....", ".##..", ".##..", "..#..", ".#...",
        ],
        '-' => &[
            ".....", ".....", ".....", "#####", ".....", ".....", ".....",
        ],
        '_' => &[
            ".....", ".....", ".....", ".....", ".....", ".....", ".....", "#####",
        ],
        '(' => &[
            "...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#.",
        ],
        ')' => &[
            ".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#...",
        ],
        '/' => &[
            ".....", "....#", "...#.", "..#..", ".#...", "#....", ".....",
        ],
        ':' => &[
            ".....", ".##..", ".##..", ".....", ".##..", ".##..", ".....",
        ],
        '%' => &[
            "##...", "##..#", "...#.", "..#..", ".#...", "#..##", "...##",
        ],
        '+' => &[
            ".....", "..#..", "..#..", "#####", "..#..", "..#..", ".....",
        ],
        '=' => &[
            ".....", ".....", "#####", ".....", "#####", ".....", ".....",
        ],
        '×' => &[
            ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", ".....",
        ],
        'µ' => &[
            ".....", ".....", "#...#", "#...#", "#...#", "##..#", "#.##.", "#....", "#....",
        ],
        _ => return None,
    })
}

/// Width in image pixels of `text` drawn at `scale` (no trailing gap).
pub fn text_width(text: &str, scale: u32) -> u32 {
    let n = text.chars().count() as u32;
    if n == 0 {
        0
    } else {
        (n * ADVANCE - 1) * scale
    }
}

/// Whether font pixel (`col`, `row`) of `c`'s glyph is ink; characters the
/// font lacks are drawn as a hollow box, so a missing glyph is visible.
fn ink(c: char, col: u32, row: u32) -> bool {
    match glyph(c) {
        Some(rows) => rows
            .get(row as usize)
            .and_then(|r| r.as_bytes().get(col as usize))
            .is_some_and(|&b| b == b'#'),
        None => row < GLYPH_ASCENT && (col == 0 || col == GLYPH_W - 1 || row == 0 || row == 6),
    }
}

fn put(img: &mut RgbImage, x: i64, y: i64, color: Rgb<u8>) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, color);
    }
}

/// Draws `text` left to right with its top-left corner (cap top) at
/// (`x`, `y`), each font pixel a `scale`×`scale` square; clipped to the image.
pub fn draw_text(img: &mut RgbImage, x: i64, y: i64, text: &str, scale: u32, color: Rgb<u8>) {
    let s = scale as i64;
    for (i, c) in text.chars().enumerate() {
        let cx = x + i as i64 * (ADVANCE as i64) * s;
        for row in 0..GLYPH_H {
            for col in 0..GLYPH_W {
                if ink(c, col, row) {
                    for dy in 0..s {
                        for dx in 0..s {
                            put(
                                img,
                                cx + col as i64 * s + dx,
                                y + row as i64 * s + dy,
                                color,
                            );
                        }
                    }
                }
            }
        }
    }
}

/// Draws `text` turned 90° counter-clockwise (reading bottom to top, as a
/// y-axis label): the text starts at (`x`, `y`), its cap top faces left and
/// it runs upwards from `y`.
pub fn draw_text_up(img: &mut RgbImage, x: i64, y: i64, text: &str, scale: u32, color: Rgb<u8>) {
    let s = scale as i64;
    for (i, c) in text.chars().enumerate() {
        let along = i as i64 * (ADVANCE as i64) * s;
        for row in 0..GLYPH_H {
            for col in 0..GLYPH_W {
                if ink(c, col, row) {
                    for dy in 0..s {
                        for dx in 0..s {
                            // Glyph column → up the image, glyph row → right.
                            put(
                                img,
                                x + row as i64 * s + dx,
                                y - (along + col as i64 * s + dy),
                                color,
                            );
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_glyph_is_five_wide_and_seven_to_nine_tall() {
        let chars = (' '..='~').chain(['×', 'µ']);
        for c in chars {
            if let Some(rows) = glyph(c) {
                assert!(
                    (GLYPH_ASCENT as usize..=GLYPH_H as usize).contains(&rows.len()),
                    "{c:?} has {} rows",
                    rows.len()
                );
                for r in rows {
                    assert_eq!(r.len(), GLYPH_W as usize, "{c:?} row {r:?}");
                    assert!(r.bytes().all(|b| b == b'#' || b == b'.'), "{c:?} row {r:?}");
                }
            }
        }
    }

    #[test]
    fn digits_and_letters_are_all_present_and_distinct() {
        let chars: Vec<char> = ('0'..='9').chain('A'..='Z').chain('a'..='z').collect();
        for &c in &chars {
            assert!(glyph(c).is_some(), "{c:?} missing");
        }
        // No two glyphs drawn the same (a copy-paste slip would make two
        // characters unreadable apart). 'l' vs 'I' and '0' vs 'O' differ too.
        for (i, &a) in chars.iter().enumerate() {
            for &b in &chars[i + 1..] {
                assert_ne!(glyph(a), glyph(b), "{a:?} and {b:?} look the same");
            }
        }
        // Only glyphs with descenders reach below the baseline.
        for c in ('0'..='9')
            .chain('A'..='Z')
            .chain("abcdefhiklmnorstuvwxz".chars())
        {
            assert_eq!(glyph(c).unwrap().len(), 7, "{c:?}");
        }
        for c in "gjpqy".chars() {
            assert_eq!(glyph(c).unwrap().len(), 9, "{c:?}");
        }
    }

    #[test]
    fn text_width_counts_advances_without_the_last_gap() {
        assert_eq!(text_width("", 2), 0);
        assert_eq!(text_width("1", 1), 5);
        assert_eq!(text_width("10k", 2), (3 * 6 - 1) * 2);
        assert_eq!(text_width("×µ", 1), 11); // counted in chars, not bytes
    }

    #[test]
    fn draw_text_puts_ink_where_the_glyph_says() {
        let white = Rgb([255, 255, 255]);
        let black = Rgb([0, 0, 0]);
        let mut img = RgbImage::from_pixel(20, 20, white);
        draw_text(&mut img, 2, 3, "1", 2, black);
        // '1': row 0 is "..#..": ink at column 2 → x 2+4..2+6, y 3..5.
        assert_eq!(*img.get_pixel(6, 3), black);
        assert_eq!(*img.get_pixel(7, 4), black);
        assert_eq!(*img.get_pixel(2, 3), white);
        // row 6 is ".###.": columns 1..=3 → x 4..=9 at y 15..=16.
        assert_eq!(*img.get_pixel(4, 15), black);
        assert_eq!(*img.get_pixel(9, 16), black);
        assert_eq!(*img.get_pixel(10, 16), white);
        let inked = img.pixels().filter(|p| **p == black).count();
        let glyph_ink: usize = glyph('1')
            .unwrap()
            .iter()
            .map(|r| r.bytes().filter(|&b| b == b'#').count())
            .sum();
        assert_eq!(inked, glyph_ink * 4);
    }

    #[test]
    fn draw_text_up_is_the_glyph_turned_counter_clockwise() {
        let white = Rgb([255, 255, 255]);
        let black = Rgb([0, 0, 0]);
        let mut img = RgbImage::from_pixel(12, 12, white);
        draw_text_up(&mut img, 1, 10, "L", 1, black);
        // 'L': column 0 is ink in every row (the stem) → the row y = 10
        // from x 1 to x 7; row 6 is all ink (the foot) → column x = 7 from
        // y 10 up to y 6.
        for x in 1..=7 {
            assert_eq!(*img.get_pixel(x, 10), black, "stem at x {x}");
        }
        for y in 6..=10 {
            assert_eq!(*img.get_pixel(7, y), black, "foot at y {y}");
        }
        assert_eq!(*img.get_pixel(3, 8), white);
        assert_eq!(img.pixels().filter(|p| **p == black).count(), 11);
    }

    #[test]
    fn missing_glyphs_draw_a_box_and_clipping_is_safe() {
        assert!(glyph('€').is_none());
        let mut img = RgbImage::from_pixel(8, 8, Rgb([0, 0, 0]));
        draw_text(&mut img, -3, -3, "€€", 3, Rgb([9, 9, 9]));
        draw_text_up(&mut img, 6, 2, "€", 3, Rgb([9, 9, 9]));
        assert!(img.pixels().any(|p| p.0 == [9, 9, 9]));
    }
}
