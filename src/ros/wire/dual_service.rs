//! ROS 2 service servers that answer both on-the-wire service mappings.
//!
//! rmw_fastrtps ("Enhanced" mapping) carries the request id outside the body, as the
//! DATA's sample identity and a related-sample-identity inline QoS; rmw_cyclonedds puts a
//! 16-byte header (client id, sequence number) in front of every request and reply body.
//! ros2-client's servers take one mapping each, and its parameter services only the
//! Enhanced one (shared/ROS2-WIRE.md), so the node serves its services here, on RustDDS
//! readers and writers of raw CDR bodies.
//!
//! Per request, the mapping is the one whose reading decodes the body exactly (whole
//! body used, at most 3 bytes of CDR padding left); if both would, the inline QoS decides
//! (present: Enhanced). A mapping can also be forced.

use futures::StreamExt;
use ros2_client::dds::rustdds::{
    self, GUID, QosPolicies, RepresentationIdentifier, SampleIdentity, SequenceNumber, Timestamp,
    TopicKind, WriteOptionsBuilder,
    no_key::{self, DeserializedCacheChange},
    serialization,
};
use serde::{Serialize, de::DeserializeOwned};
use std::marker::PhantomData;

/// Which mappings a server accepts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mappings {
    Enhanced,
    Cyclone,
    Both,
}

/// Where a reply goes, in the mapping the request came in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReplyTo {
    /// Reply with this related sample identity, no header.
    Enhanced(SampleIdentity),
    /// Reply with this header echoed in front of the body.
    Cyclone([u8; CYCLONE_HEADER_LEN]),
}

/// Length of rmw_cyclonedds' request/reply header: uint64 client id, int64 sequence.
pub const CYCLONE_HEADER_LEN: usize = 16;

/// A request that cannot be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    #[error("request of {len} bytes decodes in no accepted service mapping ({detail})")]
    Undecodable { len: usize, detail: String },
    #[error("unsupported encoding {0:?}")]
    Encoding(RepresentationIdentifier),
    #[error("DDS read error: {0}")]
    Read(String),
}

/// A service error on the DDS side.
#[derive(Debug, thiserror::Error)]
pub enum ServiceError {
    #[error("cannot create service {service}: {message}")]
    Create { service: String, message: String },
    #[error("cannot send reply on {service}: {message}")]
    Reply { service: String, message: String },
}

/// A raw CDR body as received or to be sent.
#[derive(Debug, Clone)]
pub struct RawBody {
    pub bytes: Vec<u8>,
    pub encoding: RepresentationIdentifier,
}

/// Pass-through (de)serializer adapter for [`RawBody`].
pub struct RawAdapter;

#[derive(Clone)]
pub struct RawDecoder;

#[derive(Debug, thiserror::Error)]
#[error("raw body: {0}")]
pub struct RawError(String);

const ENCODINGS: [RepresentationIdentifier; 2] = [
    RepresentationIdentifier::CDR_LE,
    RepresentationIdentifier::CDR_BE,
];

impl no_key::DeserializerAdapter<RawBody> for RawAdapter {
    type Error = RawError;
    type Decoded = RawBody;
    fn supported_encodings() -> &'static [RepresentationIdentifier] {
        &ENCODINGS
    }
    fn transform_decoded(decoded: RawBody) -> RawBody {
        decoded
    }
}

impl no_key::DefaultDecoder<RawBody> for RawAdapter {
    type Decoder = RawDecoder;
    const DECODER: RawDecoder = RawDecoder;
}

impl<'de> no_key::Decode<'de, RawBody> for RawDecoder {
    type Error = RawError;
    fn decode_bytes(
        self,
        input: &'de [u8],
        encoding: RepresentationIdentifier,
    ) -> Result<RawBody, RawError> {
        Ok(RawBody {
            bytes: input.to_vec(),
            encoding,
        })
    }
}

impl no_key::SerializerAdapter<RawBody> for RawAdapter {
    type Error = RawError;
    fn output_encoding() -> RepresentationIdentifier {
        RepresentationIdentifier::CDR_LE
    }
    fn to_bytes(value: &RawBody) -> Result<rustdds::bytes::Bytes, RawError> {
        Ok(rustdds::bytes::Bytes::copy_from_slice(&value.bytes))
    }
}

/// Decodes `bytes` as exactly one `T` (trailing CDR padding of up to 3 bytes allowed).
fn decode_exact<T: DeserializeOwned>(
    bytes: &[u8],
    encoding: RepresentationIdentifier,
) -> Result<T, String> {
    let (v, used) = serialization::deserialize_from_cdr_with_rep_id::<T>(bytes, encoding)
        .map_err(|e| e.to_string())?;
    let left = bytes.len().saturating_sub(used);
    if left > 3 || bytes[used.min(bytes.len())..].iter().any(|b| *b != 0) {
        return Err(format!("{left} bytes left over"));
    }
    Ok(v)
}

/// Reads one request body in the accepted mappings. `related` is the request's
/// related-sample-identity inline QoS; `own` its own sample identity (writer, sequence).
pub fn decode_request<Req: DeserializeOwned>(
    body: &RawBody,
    related: Option<SampleIdentity>,
    own: SampleIdentity,
    mappings: Mappings,
) -> Result<(Req, ReplyTo), DecodeError> {
    if body.encoding != RepresentationIdentifier::CDR_LE
        && body.encoding != RepresentationIdentifier::CDR_BE
    {
        return Err(DecodeError::Encoding(body.encoding));
    }
    let enhanced = || -> Result<(Req, ReplyTo), String> {
        let req = decode_exact::<Req>(&body.bytes, body.encoding)?;
        // As rmw_fastrtps: reply to the writer named in the related identity (the client's
        // reply reader) when given, with the request's own sequence number when the related
        // one is unknown.
        let mut id = related.unwrap_or(own);
        if id.writer_guid == GUID::GUID_UNKNOWN {
            id.writer_guid = own.writer_guid;
        }
        if id.sequence_number == SequenceNumber::UNKNOWN {
            id.sequence_number = own.sequence_number;
        }
        Ok((req, ReplyTo::Enhanced(id)))
    };
    let cyclone = || -> Result<(Req, ReplyTo), String> {
        if body.bytes.len() < CYCLONE_HEADER_LEN {
            return Err("shorter than the rmw_cyclonedds header".into());
        }
        let req = decode_exact::<Req>(&body.bytes[CYCLONE_HEADER_LEN..], body.encoding)?;
        let mut header = [0u8; CYCLONE_HEADER_LEN];
        header.copy_from_slice(&body.bytes[..CYCLONE_HEADER_LEN]);
        Ok((req, ReplyTo::Cyclone(header)))
    };
    let undecodable = |detail: String| DecodeError::Undecodable {
        len: body.bytes.len(),
        detail,
    };
    match mappings {
        Mappings::Enhanced => enhanced().map_err(|e| undecodable(format!("fastrtps: {e}"))),
        Mappings::Cyclone => cyclone().map_err(|e| undecodable(format!("cyclonedds: {e}"))),
        Mappings::Both => match (enhanced(), cyclone()) {
            (Ok(e), Ok(c)) => Ok(if related.is_some() { e } else { c }),
            (Ok(e), Err(_)) => Ok(e),
            (Err(_), Ok(c)) => Ok(c),
            (Err(e), Err(c)) => Err(undecodable(format!("fastrtps: {e}; cyclonedds: {c}"))),
        },
    }
}

/// The reply body (and related sample identity to send with it) for `to`.
pub fn encode_reply<Resp: Serialize>(
    to: &ReplyTo,
    resp: &Resp,
) -> Result<(Vec<u8>, Option<SampleIdentity>), String> {
    let body =
        serialization::to_vec::<Resp, byteorder::LittleEndian>(resp).map_err(|e| e.to_string())?;
    let (mut out, id) = match to {
        ReplyTo::Enhanced(id) => (body, Some(*id)),
        ReplyTo::Cyclone(header) => {
            let mut out = header.to_vec();
            out.extend_from_slice(&body);
            (out, None)
        }
    };
    // On a secured domain RustDDS's readers need the payload padded (security::Padded).
    super::security::pad_to_4(&mut out);
    Ok((out, id))
}

/// The DDS participant, publisher and subscriber that a node's services share.
pub struct ServiceHost {
    pub participant: rustdds::DomainParticipant,
    pub publisher: rustdds::Publisher,
    pub subscriber: rustdds::Subscriber,
}

impl ServiceHost {
    /// A publisher and a subscriber with `qos` on `participant`.
    pub fn new(
        participant: rustdds::DomainParticipant,
        qos: &QosPolicies,
    ) -> Result<ServiceHost, ServiceError> {
        let err = |e: &dyn std::fmt::Display| ServiceError::Create {
            service: "(all)".into(),
            message: e.to_string(),
        };
        let publisher = participant.create_publisher(qos).map_err(|e| err(&e))?;
        let subscriber = participant.create_subscriber(qos).map_err(|e| err(&e))?;
        Ok(ServiceHost {
            participant,
            publisher,
            subscriber,
        })
    }
}

/// One service (`rq/<name>Request`, `rr/<name>Reply`) on raw readers and writers.
pub struct DualServer<Req, Resp> {
    name: String,
    mappings: Mappings,
    reader: no_key::SimpleDataReader<RawBody, RawAdapter>,
    writer: no_key::DataWriter<RawBody, RawAdapter>,
    _types: PhantomData<(Req, Resp)>,
}

/// What a server hands out: a decoded request and where to reply, or why not.
pub type Incoming<Req> = Result<(Req, ReplyTo), DecodeError>;

impl<Req: DeserializeOwned + 'static, Resp: Serialize + 'static> DualServer<Req, Resp> {
    /// A server for the absolute service `name` of type `pkg/srv/Type`.
    pub fn new(
        host: &ServiceHost,
        name: &str,
        package: &str,
        type_name: &str,
        qos: &QosPolicies,
        mappings: Mappings,
    ) -> Result<Self, ServiceError> {
        let types = (
            format!("{package}::srv::dds_::{type_name}_Request_"),
            format!("{package}::srv::dds_::{type_name}_Response_"),
        );
        Self::with_types(host, name, types, qos, mappings)
    }

    /// A server for the absolute service `name` with these DDS (request, response) type
    /// names (an action's services are `pkg::action::dds_::Name_SendGoal_Request_`, ...).
    pub fn with_types(
        host: &ServiceHost,
        name: &str,
        (request_type, response_type): (String, String),
        qos: &QosPolicies,
        mappings: Mappings,
    ) -> Result<Self, ServiceError> {
        let err = |e: &dyn std::fmt::Display| ServiceError::Create {
            service: name.into(),
            message: e.to_string(),
        };
        let rq = host
            .participant
            .create_topic(
                format!("rq{name}Request"),
                request_type,
                qos,
                TopicKind::NoKey,
            )
            .map_err(|e| err(&e))?;
        let rr = host
            .participant
            .create_topic(
                format!("rr{name}Reply"),
                response_type,
                qos,
                TopicKind::NoKey,
            )
            .map_err(|e| err(&e))?;
        let reader = host
            .subscriber
            .create_simple_datareader_no_key::<RawBody, RawAdapter>(&rq, Some(qos.clone()))
            .map_err(|e| err(&e))?;
        let writer = host
            .publisher
            .create_datawriter_no_key::<RawBody, RawAdapter>(&rr, Some(qos.clone()))
            .map_err(|e| err(&e))?;
        Ok(DualServer {
            name: name.into(),
            mappings,
            reader,
            writer,
            _types: PhantomData,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// The GUIDs of its request reader and reply writer (for `ros_discovery_info`).
    pub fn guids(&self) -> (GUID, GUID) {
        use rustdds::RTPSEntity;
        (self.reader.guid(), self.writer.guid())
    }

    fn decode(&self, dcc: DeserializedCacheChange<RawBody>) -> Incoming<Req> {
        let own = SampleIdentity {
            writer_guid: dcc.writer_guid(),
            sequence_number: dcc.sequence_number,
        };
        let related = dcc.related_sample_identity();
        decode_request::<Req>(&dcc.into_value(), related, own, self.mappings)
    }

    /// Requests as they come.
    pub fn requests(&self) -> impl futures::stream::FusedStream<Item = Incoming<Req>> + '_ {
        self.reader.as_async_stream().map(move |r| match r {
            Ok(dcc) => self.decode(dcc),
            Err(e) => Err(DecodeError::Read(e.to_string())),
        })
    }

    /// Sends the reply to one request.
    pub fn reply(&self, to: &ReplyTo, resp: &Resp) -> Result<(), ServiceError> {
        let err = |message: String| ServiceError::Reply {
            service: self.name.clone(),
            message,
        };
        let (bytes, related) = encode_reply(to, resp).map_err(err)?;
        let mut opts = WriteOptionsBuilder::new().source_timestamp(Timestamp::now());
        if let Some(id) = related {
            opts = opts.related_sample_identity(id);
        }
        self.writer
            .write_with_options(
                RawBody {
                    bytes,
                    encoding: RepresentationIdentifier::CDR_LE,
                },
                opts.build(),
            )
            .map(|_| ())
            .map_err(|e| err(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::wire::messages::{SetBoolRequest, SuccessResponse, TriggerRequest};

    fn id(seq: i64) -> SampleIdentity {
        SampleIdentity {
            writer_guid: GUID::from_bytes([7; 16]),
            sequence_number: SequenceNumber::from(seq),
        }
    }

    fn le(v: &impl Serialize) -> Vec<u8> {
        serialization::to_vec::<_, byteorder::LittleEndian>(v).unwrap()
    }

    fn body(bytes: Vec<u8>) -> RawBody {
        RawBody {
            bytes,
            encoding: RepresentationIdentifier::CDR_LE,
        }
    }

    #[test]
    fn both_mappings_are_told_apart_per_request() {
        let header = [1, 2, 3, 4, 5, 6, 7, 8, 9, 0, 0, 0, 0, 0, 0, 0];
        let mut cyc = header.to_vec();
        cyc.extend(le(&SetBoolRequest { data: true }));
        let (r, to) =
            decode_request::<SetBoolRequest>(&body(cyc), None, id(3), Mappings::Both).unwrap();
        assert!(r.data);
        assert_eq!(to, ReplyTo::Cyclone(header));

        let plain = le(&SetBoolRequest { data: true });
        let (r, to) =
            decode_request::<SetBoolRequest>(&body(plain.clone()), None, id(3), Mappings::Both)
                .unwrap();
        assert!(r.data);
        assert_eq!(to, ReplyTo::Enhanced(id(3)));

        // rmw_fastrtps names the client's reply reader, with an unknown sequence number.
        let related = SampleIdentity {
            writer_guid: GUID::from_bytes([9; 16]),
            sequence_number: SequenceNumber::UNKNOWN,
        };
        let (_, to) =
            decode_request::<SetBoolRequest>(&body(plain), Some(related), id(4), Mappings::Both)
                .unwrap();
        assert_eq!(
            to,
            ReplyTo::Enhanced(SampleIdentity {
                writer_guid: GUID::from_bytes([9; 16]),
                sequence_number: SequenceNumber::from(4)
            })
        );
    }

    #[test]
    fn a_forced_mapping_refuses_the_other_and_garbage_is_an_error() {
        let plain = le(&TriggerRequest::default());
        assert!(
            decode_request::<TriggerRequest>(&body(plain), None, id(1), Mappings::Cyclone).is_err()
        );
        let mut cyc = vec![0xAB; 16];
        cyc.extend(le(&SetBoolRequest { data: false }));
        assert!(
            decode_request::<SetBoolRequest>(&body(cyc), None, id(1), Mappings::Enhanced).is_err()
        );
        let e = decode_request::<SetBoolRequest>(&body(vec![5; 40]), None, id(1), Mappings::Both)
            .unwrap_err();
        assert!(matches!(e, DecodeError::Undecodable { len: 40, .. }));
    }

    #[test]
    fn replies_echo_the_cyclone_header_or_carry_the_identity() {
        let resp = SuccessResponse {
            success: true,
            message: "ok".into(),
        };
        let (b, rel) = encode_reply(&ReplyTo::Cyclone([3; 16]), &resp).unwrap();
        assert_eq!(&b[..16], &[3; 16]);
        assert_eq!(&b[16..], &le(&resp)[..]);
        assert_eq!(rel, None);
        let (b, rel) = encode_reply(&ReplyTo::Enhanced(id(9)), &resp).unwrap();
        assert_eq!(b, le(&resp));
        assert_eq!(rel, Some(id(9)));
    }
}
