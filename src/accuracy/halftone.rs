//! What halftoning costs and how far each method is from the grey it stands for (notes §5.1):
//! threshold, Bayer, clustered-dot and Floyd–Steinberg, by [`crate::achromatic::halftone::halftone`].
//!
//! **Errors**, against the original image: `rmse_blurred`, the RMS difference after both are
//! blurred by the eye's Gaussian ([`EYE_SIGMA_PX`] pixels), and `mean_error`, the difference in
//! overall intensity (both 0–1; see [`rmse_blurred`] and [`mean_intensity_error`]).
//!
//! **Input.** The test chart ([`GreyImage::test_chart`]) of 128 × 128 (quick) or 384 × 384
//! pixels, ordered dithers with [`PATTERN_N`] × [`PATTERN_N`] patterns (the lesson's default).
//! One item is one pixel. Variant names are [`Method::name`].

use super::{Offer, Variant};
use crate::achromatic::halftone::{
    EYE_SIGMA_PX, GreyImage, Method, halftone, mean_intensity_error, rmse_blurred,
};
use crate::work::once;

/// The ordered dithers' pattern size.
pub const PATTERN_N: u32 = 4;

pub(super) fn offers(quick: bool) -> Vec<Offer> {
    Method::ALL
        .into_iter()
        .map(|method| Offer::new(method.name(), once(move || prepare(method, quick))))
        .collect()
}

/// `method` on the test chart, with its error measured.
fn prepare(method: Method, quick: bool) -> Option<Variant> {
    let size = if quick { 128 } else { 384 };
    // The size is fixed and in range, so the chart is always made; `None` would end the topic.
    let image = GreyImage::test_chart(size, size).ok()?;
    let items = u64::from(size) * u64::from(size);
    let mut always = |_| true;
    let bitmap = halftone(&image, method, PATTERN_N, &mut always).ok()??;
    let rmse = rmse_blurred(&image, &bitmap, EYE_SIGMA_PX)?;
    let mean = mean_intensity_error(&image, &bitmap)?;
    let error = vec![("rmse_blurred", rmse), ("mean_error", mean)];
    Some(Variant::new(method.name(), items, error, move || {
        halftone(&image, method, PATTERN_N, &mut |_| true).map(|b| b.map(|b| b.ink.len()))
    }))
}
