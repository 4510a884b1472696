//! The few things that differ between the browser and the desktop: the address bar, downloads.

/// The full share URL for `hash`: the page's address in the browser, the bare hash natively (which
/// `stepwise_app --open` accepts).
pub fn share_url(hash: &str) -> String {
    #[cfg(target_arch = "wasm32")]
    {
        if let Some(location) = web_sys::window().map(|w| w.location())
            && let (Ok(origin), Ok(path)) = (location.origin(), location.pathname())
        {
            return format!("{origin}{path}{hash}");
        }
    }
    hash.to_owned()
}

/// Writes `hash` into the address bar without adding a history entry.
pub fn replace_hash(hash: &str) {
    #[cfg(target_arch = "wasm32")]
    {
        if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
            let _ = history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(hash));
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    let _ = hash;
}

/// The address bar's current hash, if any (the browser only).
#[cfg(target_arch = "wasm32")]
pub fn current_hash() -> Option<String> {
    web_sys::window().and_then(|w| w.location().hash().ok())
}

/// Offers `bytes` as a download named `file_name` (the browser only).
#[cfg(target_arch = "wasm32")]
pub fn download(file_name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let fail = |what: &str| format!("the browser refused the download ({what})");
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|_| fail("blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| fail("object URL"))?;
    let saved = download_url(file_name, &url);
    let _ = web_sys::Url::revoke_object_url(&url);
    saved
}

/// Starts the download of what `url` (an object or data URL) holds as `file_name`.
#[cfg(target_arch = "wasm32")]
pub fn download_url(file_name: &str, url: &str) -> Result<(), String> {
    use wasm_bindgen::JsCast as _;
    let fail = |what: &str| format!("the browser refused the download ({what})");
    let window = web_sys::window().ok_or_else(|| fail("no window"))?;
    let document = window.document().ok_or_else(|| fail("no document"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|_| fail("anchor"))?
        .dyn_into()
        .map_err(|_| fail("anchor type"))?;
    anchor.set_href(url);
    anchor.set_download(file_name);
    anchor.click();
    Ok(())
}
