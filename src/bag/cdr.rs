//! Minimal CDR (OMG XCDR1, little endian, "final" types) as ROS 2 puts on the wire and in
//! bags: the encapsulation header `00 01 00 00`, then fields aligned to their own size
//! counted from the end of the header. Enough for bag tests and small hand-made messages;
//! the node's message structs have their own serialiser.

/// The 4-byte encapsulation header of little-endian plain CDR.
pub const HEADER_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// Builds one CDR message.
#[derive(Debug, Clone)]
pub struct CdrWriter {
    buf: Vec<u8>,
}

impl Default for CdrWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl CdrWriter {
    pub fn new() -> Self {
        CdrWriter {
            buf: HEADER_LE.to_vec(),
        }
    }

    fn align(&mut self, n: usize) {
        while !(self.buf.len() - 4).is_multiple_of(n) {
            self.buf.push(0);
        }
    }

    pub fn u8(&mut self, v: u8) -> &mut Self {
        self.buf.push(v);
        self
    }
    pub fn bool(&mut self, v: bool) -> &mut Self {
        self.u8(v as u8)
    }
    pub fn u32(&mut self, v: u32) -> &mut Self {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn i32(&mut self, v: i32) -> &mut Self {
        self.u32(v as u32)
    }
    pub fn u64(&mut self, v: u64) -> &mut Self {
        self.align(8);
        self.buf.extend_from_slice(&v.to_le_bytes());
        self
    }
    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.u64(v.to_bits())
    }
    /// A `string`: u32 length including the NUL terminator, bytes, NUL.
    pub fn string(&mut self, s: &str) -> &mut Self {
        self.u32(s.len() as u32 + 1);
        self.buf.extend_from_slice(s.as_bytes());
        self.buf.push(0);
        self
    }
    /// The u32 element count in front of an unbounded sequence.
    pub fn sequence_len(&mut self, n: usize) -> &mut Self {
        self.u32(n as u32)
    }
    pub fn finish(&mut self) -> Vec<u8> {
        std::mem::take(&mut self.buf)
    }
}

/// Why bytes did not decode.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum CdrError {
    #[error("CDR: encapsulation header {0:02x?} is not little-endian plain CDR (00 01 00 00)")]
    Header([u8; 4]),
    #[error("CDR: message ends at byte {len}, needed {need} more at offset {at}")]
    Short { at: usize, need: usize, len: usize },
    #[error("CDR: string at offset {at} is not NUL-terminated UTF-8")]
    BadString { at: usize },
}

/// Reads one CDR message field by field.
#[derive(Debug)]
pub struct CdrReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> CdrReader<'a> {
    pub fn new(buf: &'a [u8]) -> Result<Self, CdrError> {
        let header: [u8; 4] =
            buf.get(..4)
                .and_then(|h| h.try_into().ok())
                .ok_or(CdrError::Short {
                    at: 0,
                    need: 4,
                    len: buf.len(),
                })?;
        if header != HEADER_LE {
            return Err(CdrError::Header(header));
        }
        Ok(CdrReader { buf, pos: 4 })
    }

    fn take(&mut self, align: usize, n: usize) -> Result<&'a [u8], CdrError> {
        let pad = (align - (self.pos - 4) % align) % align;
        let at = self.pos + pad;
        let end = at.checked_add(n).filter(|&e| e <= self.buf.len());
        match end {
            Some(end) => {
                self.pos = end;
                Ok(&self.buf[at..end])
            }
            None => Err(CdrError::Short {
                at,
                need: n,
                len: self.buf.len(),
            }),
        }
    }

    pub fn u8(&mut self) -> Result<u8, CdrError> {
        Ok(self.take(1, 1)?[0])
    }
    pub fn bool(&mut self) -> Result<bool, CdrError> {
        Ok(self.u8()? != 0)
    }
    pub fn u32(&mut self) -> Result<u32, CdrError> {
        let b = self.take(4, 4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    pub fn i32(&mut self) -> Result<i32, CdrError> {
        Ok(self.u32()? as i32)
    }
    pub fn u64(&mut self) -> Result<u64, CdrError> {
        let b = self.take(8, 8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(u64::from_le_bytes(a))
    }
    pub fn f64(&mut self) -> Result<f64, CdrError> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn string(&mut self) -> Result<String, CdrError> {
        let len = self.u32()? as usize;
        let at = self.pos;
        let bytes = self.take(1, len)?;
        match bytes.split_last() {
            Some((0, text)) => std::str::from_utf8(text)
                .map(str::to_string)
                .map_err(|_| CdrError::BadString { at }),
            _ => Err(CdrError::BadString { at }),
        }
    }
    pub fn sequence_len(&mut self) -> Result<usize, CdrError> {
        Ok(self.u32()? as usize)
    }
    /// Bytes not yet read (trailing alignment padding may remain at the end of a message).
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn std_msgs_string_matches_the_wire() {
        // std_msgs/String "hi" as rclpy serialises it.
        let bytes = CdrWriter::new().string("hi").finish();
        assert_eq!(bytes, [0, 1, 0, 0, 3, 0, 0, 0, b'h', b'i', 0]);
        let mut r = CdrReader::new(&bytes).unwrap();
        assert_eq!(r.string().unwrap(), "hi");
    }

    #[test]
    fn alignment_counts_from_after_the_header() {
        let bytes = CdrWriter::new().u8(7).f64(1.5).u32(9).finish();
        assert_eq!(bytes.len(), 4 + 8 + 8 + 4);
        let mut r = CdrReader::new(&bytes).unwrap();
        assert_eq!(r.u8().unwrap(), 7);
        assert_eq!(r.f64().unwrap(), 1.5);
        assert_eq!(r.u32().unwrap(), 9);
        assert!(matches!(r.u32(), Err(CdrError::Short { .. })));
    }

    #[test]
    fn rejects_big_endian_and_xcdr2() {
        assert_eq!(
            CdrReader::new(&[0, 9, 0, 0]).unwrap_err(),
            CdrError::Header([0, 9, 0, 0])
        );
    }
}
