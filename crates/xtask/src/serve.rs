//! A small static file server for `web/dist/`, on loopback only. It sends a file's precompressed
//! copy (`.br`, `.gz`, which the web build writes for the module) to clients that accept it.

use std::io::{BufRead as _, BufReader, Write as _};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};

use anyhow::Context as _;

/// Binds `127.0.0.1:port` (0 picks a free port) and returns the listener.
pub fn bind(port: u16) -> anyhow::Result<TcpListener> {
    TcpListener::bind(("127.0.0.1", port)).with_context(|| format!("binding 127.0.0.1:{port}"))
}

/// Serves files from `dir` on `listener` until the process ends, one thread per connection.
pub fn serve(listener: &TcpListener, dir: &Path) {
    for stream in listener.incoming().flatten() {
        let dir = dir.to_path_buf();
        std::thread::spawn(move || {
            let _ = respond(stream, &dir);
        });
    }
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" => "text/javascript; charset=utf-8",
        "wasm" => "application/wasm",
        "json" => "application/json",
        "png" => "image/png",
        "svg" => "image/svg+xml",
        "css" => "text/css",
        _ => "application/octet-stream",
    }
}

fn respond(mut stream: TcpStream, dir: &Path) -> std::io::Result<()> {
    let mut reader = BufReader::new(stream.try_clone()?);
    let mut request_line = String::new();
    reader.read_line(&mut request_line)?;
    // Read the headers; only the accepted encodings matter here.
    let mut accepts = Vec::new();
    let mut header = String::new();
    while reader.read_line(&mut header)? > 2 {
        if let Some((name, value)) = header.split_once(':')
            && name.trim().eq_ignore_ascii_case("accept-encoding")
        {
            accepts.extend(value.split(',').map(|coding| {
                coding
                    .split(';')
                    .next()
                    .unwrap_or("")
                    .trim()
                    .to_ascii_lowercase()
            }));
        }
        header.clear();
    }
    let mut parts = request_line.split_whitespace();
    let method = parts.next().unwrap_or("");
    let target = parts.next().unwrap_or("/");
    let path = target.split(['?', '#']).next().unwrap_or("/");
    let file = resolve(dir, path);
    let found = file.and_then(|f| {
        let (encoding, bytes) = precompressed(&f, &accepts)
            .or_else(|| std::fs::read(&f).ok().map(|bytes| (None, bytes)))?;
        Some((f, encoding, bytes))
    });
    if let ("GET" | "HEAD", Some((file, encoding, bytes))) = (method, found) {
        let encoding = encoding.map_or_else(String::new, |coding| {
            format!("Content-Encoding: {coding}\r\nVary: Accept-Encoding\r\n")
        });
        let head = format!(
            "HTTP/1.1 200 OK\r\nContent-Type: {}\r\nContent-Length: {}\r\n{encoding}Cache-Control: no-cache\r\nConnection: close\r\n\r\n",
            content_type(&file),
            bytes.len()
        );
        stream.write_all(head.as_bytes())?;
        if method == "GET" {
            stream.write_all(&bytes)?;
        }
    } else {
        let body = b"not found";
        let head = format!(
            "HTTP/1.1 404 Not Found\r\nContent-Type: text/plain\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
            body.len()
        );
        stream.write_all(head.as_bytes())?;
        stream.write_all(body)?;
    }
    stream.flush()
}

/// The precompressed copy of `file` (`.br`, else `.gz`) the client accepts, with its encoding.
fn precompressed(file: &Path, accepts: &[String]) -> Option<(Option<&'static str>, Vec<u8>)> {
    [("br", "br"), ("gzip", "gz")]
        .into_iter()
        .filter(|(coding, _)| accepts.iter().any(|accepted| accepted == coding))
        .find_map(|(coding, extension)| {
            let mut name = file.as_os_str().to_owned();
            name.push(".");
            name.push(extension);
            std::fs::read(PathBuf::from(name))
                .ok()
                .map(|bytes| (Some(coding), bytes))
        })
}

/// The file for a request path, refusing anything that leaves `dir`.
fn resolve(dir: &Path, path: &str) -> Option<PathBuf> {
    let relative = path.trim_start_matches('/');
    let relative = if relative.is_empty() {
        "index.html"
    } else {
        relative
    };
    if relative
        .split('/')
        .any(|part| part == ".." || part.contains('\\'))
    {
        return None;
    }
    let file = dir.join(relative);
    file.is_file().then_some(file)
}
