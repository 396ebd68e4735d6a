//! The design explorer: the web page served at `/`, from assets compiled
//! into the binary (`src/api/explorer/`), so the page needs no internet, no
//! CDN and no build step. It is plain HTML, CSS and JavaScript that calls the
//! public API like any other front end (`/v1/examples/reference`,
//! `/v1/analyze`, `/v1/sweep`).
//!
//! Caching: every asset is revalidated on each load (`no-cache`) against a
//! strong ETag computed at compile time from its bytes, so a new binary is
//! picked up at once and an unchanged asset costs a 304.

use axum::Router;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;

/// One embedded file.
struct Asset {
    bytes: &'static [u8],
    content_type: &'static str,
    etag: u64,
}

/// FNV-1a, 64 bits: a content tag for the ETag (not a security boundary).
const fn fnv1a(bytes: &[u8]) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325_u64;
    let mut i = 0;
    while i < bytes.len() {
        hash ^= bytes[i] as u64;
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    hash
}

macro_rules! asset {
    ($file:literal, $content_type:literal) => {{
        const BYTES: &[u8] = include_bytes!(concat!("explorer/", $file));
        Asset {
            bytes: BYTES,
            content_type: $content_type,
            etag: fnv1a(BYTES),
        }
    }};
}

static INDEX_HTML: Asset = asset!("index.html", "text/html; charset=utf-8");
static APP_JS: Asset = asset!("app.js", "text/javascript; charset=utf-8");
static CHARTS_JS: Asset = asset!("charts.js", "text/javascript; charset=utf-8");
static STYLE_CSS: Asset = asset!("style.css", "text/css; charset=utf-8");
static ICON_SVG: Asset = asset!("icon.svg", "image/svg+xml");

/// The page may load only its own scripts and styles and talk only to this
/// service; inline script is not needed and so not allowed.
const CONTENT_SECURITY_POLICY: &str = "default-src 'none'; script-src 'self'; \
    style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; \
    base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

fn serve(asset: &'static Asset, request: &HeaderMap) -> Response {
    let etag = format!("\"{:016x}\"", asset.etag);
    let mut headers = HeaderMap::new();
    headers.insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static(asset.content_type),
    );
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    headers.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    if let Ok(v) = HeaderValue::from_str(&etag) {
        headers.insert(header::ETAG, v);
    }
    if asset.content_type.starts_with("text/html") {
        headers.insert(
            header::CONTENT_SECURITY_POLICY,
            HeaderValue::from_static(CONTENT_SECURITY_POLICY),
        );
        headers.insert(
            header::REFERRER_POLICY,
            HeaderValue::from_static("no-referrer"),
        );
    }
    let fresh = request
        .get_all(header::IF_NONE_MATCH)
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .any(|t| {
            let t = t.trim();
            t == "*" || t.trim_start_matches("W/") == etag
        });
    if fresh {
        return (StatusCode::NOT_MODIFIED, headers).into_response();
    }
    (headers, asset.bytes).into_response()
}

/// `/` and the page's assets under `/explorer/`.
pub fn routes() -> Router {
    let assets: [(&str, &'static Asset); 5] = [
        ("/", &INDEX_HTML),
        ("/explorer/app.js", &APP_JS),
        ("/explorer/charts.js", &CHARTS_JS),
        ("/explorer/style.css", &STYLE_CSS),
        ("/explorer/icon.svg", &ICON_SVG),
    ];
    assets
        .into_iter()
        .fold(Router::new(), |router, (path, asset)| {
            router.route(
                path,
                get(move |h: HeaderMap| async move { serve(asset, &h) }),
            )
        })
}

#[cfg(test)]
mod tests {
    use super::fnv1a;

    #[test]
    fn the_content_tag_is_fnv1a() {
        // Published FNV-1a 64 test vectors.
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
