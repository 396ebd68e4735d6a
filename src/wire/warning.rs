//! The response-level `warnings`: what a request was accepted with but is
//! approximated, or where sailtrim's answer may differ from the tool the
//! input came from (AVL). Each names where it comes from — a JSON pointer,
//! and for an AVL file its line and keyword — and what is approximated.

use serde::{Deserialize, Serialize};

use sailtrim_physics::geometry::avl;

/// Something accepted but approximated or left out.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Warning {
    /// JSON pointer (RFC 6901) to the request field the warning concerns.
    pub pointer: String,
    /// For an AVL file (`geometry.avl`): the 1-based line of the keyword or data line concerned.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub avl_line: Option<usize>,
    /// For an AVL file: the keyword (`BODY`, `DESIGN`, `AFILE`, `CLAF`, …) or header item (`iYsym`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub keyword: Option<String>,
    /// What is approximated or left out, and how much it may change the answer.
    pub message: String,
}

impl Warning {
    /// An AVL import warning of the file at `pointer`.
    pub fn avl(w: &avl::Warning, pointer: &str) -> Warning {
        Warning {
            pointer: pointer.to_string(),
            avl_line: Some(w.line),
            keyword: Some(w.keyword.clone()),
            message: w.message.clone(),
        }
    }

    /// A warning on the field at `pointer`.
    pub fn field(pointer: impl Into<String>, message: impl Into<String>) -> Warning {
        Warning {
            pointer: pointer.into(),
            avl_line: None,
            keyword: None,
            message: message.into(),
        }
    }
}
