//! The serialized FMU-state format.
//!
//! ```text
//! offset  size  content
//! 0       8     magic  b"RFMI2ST\0"
//! 8       4     format version, u32 little-endian (currently 2)
//! 12      4     GUID length n, u32 little-endian
//! 16      n     the model GUID, UTF-8
//! 16+n    8     payload length m, u64 little-endian
//! 24+n    m     payload: postcard encoding of the instance core (state,
//!               values, model, times, dirty flags); f64 as their 8 raw bytes
//! Version 2 added the flag of the outputs without direct feedthrough.
//! ```
//! A buffer with another magic, version or GUID, a wrong length or a payload
//! that does not decode is refused.

use serde::de::DeserializeOwned;
use serde::Serialize;

pub const MAGIC: &[u8; 8] = b"RFMI2ST\0";
pub const VERSION: u32 = 2;

pub(crate) fn encode<T: Serialize>(guid: &str, value: &T) -> Result<Vec<u8>, String> {
    let payload = postcard::to_allocvec(value).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(24 + guid.len() + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    let n = u32::try_from(guid.len()).map_err(|_| "GUID too long".to_owned())?;
    out.extend_from_slice(&n.to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

fn take<'a>(bytes: &mut &'a [u8], n: usize) -> Result<&'a [u8], String> {
    if bytes.len() < n {
        return Err("the serialized FMU state is truncated".to_owned());
    }
    let (head, rest) = bytes.split_at(n);
    *bytes = rest;
    Ok(head)
}

fn u32_le(b: &[u8]) -> u32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(b);
    u32::from_le_bytes(a)
}

pub(crate) fn decode<T: DeserializeOwned>(guid: &str, mut bytes: &[u8]) -> Result<T, String> {
    if take(&mut bytes, 8)? != MAGIC {
        return Err("not an FMU state of this FMU (bad magic)".to_owned());
    }
    let version = u32_le(take(&mut bytes, 4)?);
    if version != VERSION {
        return Err(format!(
            "FMU state format version {version}, expected {VERSION}"
        ));
    }
    let n = u32_le(take(&mut bytes, 4)?) as usize;
    let g = take(&mut bytes, n)?;
    if g != guid.as_bytes() {
        return Err(format!(
            "FMU state of model {}, not of this model {guid}",
            String::from_utf8_lossy(g)
        ));
    }
    let mut l = [0u8; 8];
    l.copy_from_slice(take(&mut bytes, 8)?);
    let m = u64::from_le_bytes(l);
    if m != bytes.len() as u64 {
        return Err(format!(
            "the serialized FMU state is truncated or too long (payload length {m}, {} bytes follow)",
            bytes.len()
        ));
    }
    postcard::from_bytes(bytes).map_err(|e| format!("corrupt FMU state: {e}"))
}
