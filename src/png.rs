//! A figure's SVG as PNG (feature `png`, which `cli` enables; resvg: pure Rust, the bundled
//! DejaVu Sans as its sans-serif face): 16 cm at 300 dots per inch.

/// PNG width (px): 16 cm at 300 dpi.
pub const WIDTH_PX: u32 = 1890;

/// `svg` rasterised `WIDTH_PX` wide on white, PNG-encoded.
pub fn rasterise(svg: &str) -> Result<Vec<u8>, String> {
    use resvg::{tiny_skia, usvg};
    let mut options = usvg::Options::default();
    let db = options.fontdb_mut();
    db.load_font_data(include_bytes!("../assets/fonts/DejaVuSans.ttf").to_vec());
    db.set_sans_serif_family("DejaVu Sans");
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| e.to_string())?;
    let size = tree.size();
    let scale = WIDTH_PX as f32 / size.width();
    let height = (size.height() * scale).ceil() as u32;
    let mut pixmap =
        tiny_skia::Pixmap::new(WIDTH_PX, height.max(1)).ok_or("the figure has no size")?;
    pixmap.fill(tiny_skia::Color::WHITE);
    let transform = tiny_skia::Transform::from_scale(scale, scale);
    resvg::render(&tree, transform, &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| e.to_string())
}
