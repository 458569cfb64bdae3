//! The character-level lexer, written with nom: turns a file's text into
//! tokens that each carry their byte span. Context-free: identifiers are
//! interned here but resolved only when the parser consumes them.

use crate::intern::{Interner, Sym};
use crate::keywords::Keyword;
use nom::branch::alt;
use nom::bytes::complete::{tag, take_while, take_while1};
use nom::character::complete::anychar;
use nom::combinator::{map_opt, recognize};
use nom::sequence::pair;
use nom::{IResult, Parser};

/// Punctuation tokens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Punct {
    LBrace,
    RBrace,
    LParen,
    RParen,
    LBracket,
    RBracket,
    Lt,
    Gt,
    Le,
    Ge,
    Ne,
    Comma,
    Semicolon,
    Dot,
    Plus,
    Minus,
    Star,
    Slash,
    Eq,
    Bang,
    Question,
    Colon,
    Amp,
    Pipe,
    Hash,
    /// One of `^ % @ $ \ ~ ' `` ` ``: tokenised, accepted by no rule.
    Other(u8),
}

impl Punct {
    /// The punctuation as written.
    pub fn as_str(self) -> &'static str {
        match self {
            Punct::LBrace => "{",
            Punct::RBrace => "}",
            Punct::LParen => "(",
            Punct::RParen => ")",
            Punct::LBracket => "[",
            Punct::RBracket => "]",
            Punct::Lt => "<",
            Punct::Gt => ">",
            Punct::Le => "<=",
            Punct::Ge => ">=",
            Punct::Ne => "!=",
            Punct::Comma => ",",
            Punct::Semicolon => ";",
            Punct::Dot => ".",
            Punct::Plus => "+",
            Punct::Minus => "-",
            Punct::Star => "*",
            Punct::Slash => "/",
            Punct::Eq => "=",
            Punct::Bang => "!",
            Punct::Question => "?",
            Punct::Colon => ":",
            Punct::Amp => "&",
            Punct::Pipe => "|",
            Punct::Hash => "#",
            Punct::Other(b'^') => "^",
            Punct::Other(b'%') => "%",
            Punct::Other(b'@') => "@",
            Punct::Other(b'$') => "$",
            Punct::Other(b'\\') => "\\",
            Punct::Other(b'~') => "~",
            Punct::Other(b'\'') => "'",
            Punct::Other(_) => "`",
        }
    }
}

/// What a token is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TokenKind {
    /// A number literal: its value is `Lexed::values[at]` (kept beside
    /// the tokens so that a token takes 16 bytes, not 24).
    Number {
        /// Index of the value.
        at: u32,
    },
    /// A vector literal of two to five plain (optionally signed) numbers,
    /// `<1, -2.5, 3>`, read in one piece so that big meshes lex and parse
    /// quickly: `n` components from `Lexed::values[at]`.
    Vector {
        /// Index of the first component.
        at: u32,
        /// Number of components.
        n: u8,
    },
    /// A string literal: index into the file's string table.
    Str(u32),
    /// An identifier.
    Ident(Sym),
    /// A reserved word.
    Keyword(Keyword),
    /// Punctuation.
    Punct(Punct),
    /// End of the file.
    Eof,
}

/// A token and its byte range in its file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Token {
    /// What it is.
    pub kind: TokenKind,
    /// First byte.
    pub start: u32,
    /// One past the last byte.
    pub end: u32,
}

/// A lexical error at a byte offset.
#[derive(Clone, Debug, PartialEq)]
pub struct LexError {
    /// Byte offset of the problem.
    pub offset: u32,
    /// Length of the offending text (at least 1).
    pub len: u32,
    /// What is wrong.
    pub message: String,
}

/// The lexed contents of one file.
#[derive(Default)]
pub struct Lexed {
    /// Tokens, ending with `Eof`.
    pub tokens: Vec<Token>,
    /// String literal contents, raw.
    pub strings: Vec<String>,
    /// Components of the vector literals and values of the number
    /// literals, one after another.
    pub values: Vec<f64>,
}

impl Lexed {
    /// The components of vector literal token `Vector { at, n }`.
    pub fn vector(&self, at: u32, n: u8) -> &[f64] {
        &self.values[at as usize..at as usize + n as usize]
    }

    /// The value of number token `Number { at }`.
    pub fn number(&self, at: u32) -> f64 {
        self.values[at as usize]
    }
}

/// The white space a folded vector literal may hold.
fn skip_space(s: &str) -> &str {
    let n = s
        .bytes()
        .position(|c| !matches!(c, b' ' | b'\t' | b'\r' | b'\n'))
        .unwrap_or(s.len());
    &s[n..]
}

/// Length of the run of ASCII digits that starts `b`.
fn digits(b: &[u8]) -> usize {
    b.iter().position(|c| !c.is_ascii_digit()).unwrap_or(b.len())
}

/// Longest string literal or identifier POV-Ray accepts.
pub const MAX_NAME_LEN: usize = 255;

fn identifier(i: &str) -> IResult<&str, &str> {
    recognize(pair(
        take_while1(|c: char| c.is_ascii_alphabetic() || c == '_'),
        take_while(|c: char| c.is_ascii_alphanumeric() || c == '_'),
    ))
    .parse(i)
}

/// Mantissa of a number, `digits [. [digits]]` or `. digits`: the rest
/// and the mantissa. Scanned byte by byte: big meshes are mostly numbers.
fn mantissa(i: &str) -> Option<(&str, &str)> {
    let b = i.as_bytes();
    let int = digits(b);
    let len = if int > 0 {
        match b.get(int) {
            Some(b'.') => int + 1 + digits(&b[int + 1..]),
            _ => int,
        }
    } else if b.first() == Some(&b'.') && b.get(1).is_some_and(u8::is_ascii_digit) {
        1 + digits(&b[1..])
    } else {
        return None;
    };
    Some((&i[len..], &i[..len]))
}

/// Exponent with the digits POV-Ray accepts, as the rest and (sign,
/// digits); `e` or `e+` alone count as 0.
fn exponent(i: &str) -> Option<(&str, (&str, &str))> {
    let b = i.as_bytes();
    if !matches!(b.first(), Some(b'e' | b'E')) {
        return None;
    }
    let sign = usize::from(matches!(b.get(1), Some(b'+' | b'-')));
    let n = digits(&b[1 + sign..]);
    Some((&i[1 + sign + n..], (&i[1..1 + sign], &i[1 + sign..1 + sign + n])))
}

fn punct(i: &str) -> IResult<&str, Punct> {
    let two = alt((
        tag("<=").map(|_| Punct::Le),
        tag(">=").map(|_| Punct::Ge),
        tag("!=").map(|_| Punct::Ne),
    ));
    let one = map_opt(anychar, |c| {
        Some(match c {
            '{' => Punct::LBrace,
            '}' => Punct::RBrace,
            '(' => Punct::LParen,
            ')' => Punct::RParen,
            '[' => Punct::LBracket,
            ']' => Punct::RBracket,
            '<' => Punct::Lt,
            '>' => Punct::Gt,
            ',' => Punct::Comma,
            ';' => Punct::Semicolon,
            '.' => Punct::Dot,
            '+' => Punct::Plus,
            '-' => Punct::Minus,
            '*' => Punct::Star,
            '/' => Punct::Slash,
            '=' => Punct::Eq,
            '!' => Punct::Bang,
            '?' => Punct::Question,
            ':' => Punct::Colon,
            '&' => Punct::Amp,
            '|' => Punct::Pipe,
            '#' => Punct::Hash,
            '^' | '%' | '@' | '$' | '\\' | '~' | '\'' | '`' => Punct::Other(c as u8),
            _ => return None,
        })
    });
    alt((two, one)).parse(i)
}

struct Lexer<'a, 'i> {
    text: &'a str,
    rest: &'a str,
    interner: &'i mut Interner,
    out: Lexed,
}

impl<'a> Lexer<'a, '_> {
    fn offset(&self) -> u32 {
        (self.text.len() - self.rest.len()) as u32
    }

    fn error(&self, at: u32, len: u32, message: impl Into<String>) -> LexError {
        LexError {
            offset: at,
            len: len.max(1),
            message: message.into(),
        }
    }

    /// Skips whitespace, NUL, Ctrl-Z and comments (block comments nest).
    fn skip_trivia(&mut self) -> Result<(), LexError> {
        loop {
            let skip = self
                .rest
                .bytes()
                .position(|c| !(c.is_ascii_whitespace() || c == 0x0b || c == 0 || c == 0x1a))
                .unwrap_or(self.rest.len());
            self.rest = &self.rest[skip..];
            if let Some(after) = self.rest.strip_prefix("//") {
                let end = after.find('\n').map_or(after.len(), |p| p + 1);
                self.rest = &after[end..];
            } else if self.rest.starts_with("/*") {
                let start = self.offset();
                self.skip_block_comment(start)?;
            } else {
                return Ok(());
            }
        }
    }

    fn skip_block_comment(&mut self, start: u32) -> Result<(), LexError> {
        let bytes = self.rest.as_bytes();
        let mut depth = 0usize;
        let mut i = 0;
        while i + 1 < bytes.len() {
            if bytes[i] == b'/' && bytes[i + 1] == b'*' {
                depth += 1;
                i += 2;
            } else if bytes[i] == b'*' && bytes[i + 1] == b'/' {
                depth -= 1;
                i += 2;
                if depth == 0 {
                    self.rest = &self.rest[i..];
                    return Ok(());
                }
            } else {
                i += 1;
            }
        }
        Err(self.error(start, 2, "No */ closing comment found."))
    }

    fn push(&mut self, kind: TokenKind, start: u32) {
        let end = self.offset();
        self.out.tokens.push(Token { kind, start, end });
    }

    fn push_number(&mut self, x: f64, start: u32) {
        let at = self.out.values.len() as u32;
        self.out.values.push(x);
        self.push(TokenKind::Number { at }, start);
    }

    fn string(&mut self, start: u32) -> Result<(), LexError> {
        let body = &self.rest[1..];
        let bytes = body.as_bytes();
        let mut i = 0;
        loop {
            match bytes.get(i) {
                None => return Err(self.error(start, 1, "No end quote for string.")),
                Some(b'"') => break,
                Some(b'\\') => match bytes.get(i + 1) {
                    Some(b'\n') | Some(b'\r') => {
                        return Err(self.error(start, i as u32 + 2, "Unterminated string literal."))
                    }
                    None => return Err(self.error(start, 1, "No end quote for string.")),
                    Some(_) => i += 2,
                },
                Some(_) => i += 1,
            }
        }
        let content = &body[..i];
        if content.len() > MAX_NAME_LEN {
            return Err(self.error(start, i as u32 + 2, "String too long."));
        }
        let index = self.out.strings.len() as u32;
        self.out.strings.push(content.to_string());
        self.rest = &body[i + 1..];
        self.push(TokenKind::Str(index), start);
        Ok(())
    }

    fn number(&mut self, start: u32) -> Result<bool, LexError> {
        if let Some((after, x)) = plain_number(self.rest) {
            self.rest = after;
            self.push_number(x, start);
            return Ok(true);
        }
        let Some((after, m, x)) = general_number(self.rest) else {
            return Ok(false);
        };
        if after.starts_with('.') && (m.contains('.') || after[1..].starts_with(|c: char| c.is_ascii_digit())) {
            let at = start + (self.rest.len() - after.len()) as u32;
            return Err(self.error(at, 1, "Unexpected additional '.' in floating-point number"));
        }
        self.rest = after;
        self.push_number(x, start);
        Ok(true)
    }

    /// Reads `<n, n[, n[, n[, n]]]>` of plain numbers, each with at most one
    /// sign, with only spaces between, as one `Vector` token; anything else
    /// (an expression, a comment, more components) is left to the ordinary
    /// tokens. Not after an operand, where `<` may compare.
    fn vector(&mut self, start: u32) -> bool {
        if self.out.tokens.last().is_some_and(|prev| ends_operand(prev.kind)) {
            return false;
        }
        let mut rest = &self.rest[1..];
        let mut comps = [0.0f64; 5];
        let mut n = 0;
        loop {
            rest = skip_space(rest);
            let negative = rest.starts_with('-');
            if rest.starts_with(['-', '+']) {
                rest = skip_space(&rest[1..]);
            }
            let Some((after, x)) = plain_number(rest).or_else(|| general_number(rest).map(|(after, _, x)| (after, x)))
            else {
                return false;
            };
            if after.starts_with(|c: char| c == '.' || c.is_ascii_alphanumeric() || c == '_') || n == 5 {
                return false;
            }
            comps[n] = if negative { -x } else { x };
            n += 1;
            rest = skip_space(after);
            match rest.as_bytes().first() {
                Some(b',') => rest = &rest[1..],
                Some(b'>') if n >= 2 => {
                    rest = &rest[1..];
                    break;
                }
                _ => return false,
            }
        }
        let at = self.out.values.len() as u32;
        self.out.values.extend_from_slice(&comps[..n]);
        self.rest = rest;
        self.push(TokenKind::Vector { at, n: n as u8 }, start);
        true
    }

    fn run(mut self) -> Result<Lexed, LexError> {
        let end = self.tokens_until(u32::MAX)?;
        self.push(TokenKind::Eof, end);
        // Big files leave up to half their lists unused.
        self.out.tokens.shrink_to_fit();
        self.out.values.shrink_to_fit();
        Ok(self.out)
    }

    /// Lexes tokens until one would start at or after byte `stop`, or the
    /// text ends: returns where that next token (or the end) is.
    fn tokens_until(&mut self, stop: u32) -> Result<u32, LexError> {
        loop {
            self.skip_trivia()?;
            let start = self.offset();
            if start >= stop {
                return Ok(start);
            }
            let Some(&c) = self.rest.as_bytes().first() else {
                return Ok(start);
            };
            if c == b'"' {
                self.string(start)?;
            } else if c.is_ascii_digit() || (c == b'.' && self.rest.as_bytes().get(1).is_some_and(u8::is_ascii_digit)) {
                self.number(start)?;
            } else if c.is_ascii_alphabetic() || c == b'_' {
                let (after, word) = identifier(self.rest).expect("a letter starts an identifier");
                if word.len() > MAX_NAME_LEN {
                    return Err(self.error(start, word.len() as u32, "String too long."));
                }
                let kind = match Keyword::lookup(word) {
                    Some(k) => TokenKind::Keyword(k),
                    None => TokenKind::Ident(self.interner.intern(word)),
                };
                self.rest = after;
                self.push(kind, start);
            } else if c == b'<' && self.vector(start) {
                continue;
            } else if let Ok((after, p)) = punct(self.rest) {
                self.rest = after;
                self.push(TokenKind::Punct(p), start);
            } else {
                let len = self.rest.chars().next().map_or(1, char::len_utf8);
                return Err(self.error(
                    start,
                    len as u32,
                    format!("Illegal character in input file, value is {c:02x}."),
                ));
            }
        }
    }
}

/// Whether a token of this kind ends an operand, after which `<` compares
/// and does not open a vector literal.
fn ends_operand(kind: TokenKind) -> bool {
    matches!(
        kind,
        TokenKind::Number { .. }
            | TokenKind::Str(_)
            | TokenKind::Ident(_)
            | TokenKind::Punct(Punct::RParen | Punct::RBracket)
    )
}

/// A number literal at the start of `rest` read the general way: the
/// text after it, its mantissa, and the value `str::parse` gives for the
/// literal (`e` without digits counts as no exponent).
fn general_number(rest: &str) -> Option<(&str, &str, f64)> {
    let (after, m) = mantissa(rest)?;
    let (after, literal) = match exponent(after) {
        Some((a, (_, digits))) if !digits.is_empty() => (a, &rest[..rest.len() - a.len()]),
        Some((a, _)) => (a, m),
        None => (after, m),
    };
    Some((after, m, literal.parse().unwrap_or(0.0)))
}

/// The powers of ten an f64 holds exactly.
const EXACT_POWERS_OF_TEN: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20,
    1e21, 1e22,
];

/// A number literal that is a plain mantissa of at most 19 characters (no
/// exponent or second dot after it) whose value is exact, read in one
/// pass: the rest of the text and the value. Its digits as an integer of
/// at most 2^53 over at most 10^22 are two exact f64s, and their one
/// correctly rounded quotient is what `str::parse` gives (Clinger's fast
/// path). None for anything else, which the general path reads.
fn plain_number(s: &str) -> Option<(&str, f64)> {
    const MAX_LEN: usize = 19;
    let b = s.as_bytes();
    let mut whole: u64 = 0;
    let mut digits = 0;
    let mut dot = None;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            c @ b'0'..=b'9' => {
                whole = whole.wrapping_mul(10).wrapping_add(u64::from(c - b'0'));
                digits += 1;
            }
            b'.' if dot.is_none() => dot = Some(i),
            _ => break,
        }
        i += 1;
        if i > MAX_LEN {
            return None;
        }
    }
    if digits == 0 || matches!(b.get(i), Some(b'.' | b'e' | b'E')) || whole > 1 << 53 {
        return None;
    }
    let after_dot = dot.map_or(0, |d| i - d - 1);
    Some((&s[i..], whole as f64 / EXACT_POWERS_OF_TEN[after_dot]))
}

/// Files at least this long per thread are lexed in parallel pieces.
const PIECE_BYTES: usize = 1 << 20;

/// Lexes a whole file; a big one in pieces on all threads, with the
/// tokens (and symbol numbers) the one-piece lexer gives.
pub fn lex(text: &str, interner: &mut Interner) -> Result<Lexed, LexError> {
    lex_in(
        text,
        interner,
        rayon::current_num_threads().min(text.len() / PIECE_BYTES),
    )
}

/// [`lex`] in up to `pieces` pieces.
fn lex_in(text: &str, interner: &mut Interner, pieces: usize) -> Result<Lexed, LexError> {
    if pieces >= 2 {
        if let Some(lexed) = lex_in_pieces(text, interner, pieces) {
            return Ok(lexed);
        }
    }
    lex_whole(text, interner)
}

fn lex_whole(text: &str, interner: &mut Interner) -> Result<Lexed, LexError> {
    Lexer {
        text,
        rest: text,
        interner,
        out: Lexed::default(),
    }
    .run()
}

/// One piece of a file lexed on its own: its tokens (no `Eof`), its own
/// symbols, and where the token after its last starts.
struct Piece {
    lexed: Lexed,
    symbols: Interner,
    next: u32,
}

/// Lexes `text[from..]` up to the first token at or after `stop`.
fn lex_piece(text: &str, from: usize, stop: usize, interner: &mut Interner) -> Result<(Lexed, u32), LexError> {
    let mut lexer = Lexer {
        text,
        rest: &text[from..],
        interner,
        out: Lexed::default(),
    };
    let next = lexer.tokens_until(stop as u32)?;
    Ok((lexer.out, next))
}

/// Lexes `text` as `pieces` pieces that start at line starts, in parallel,
/// and joins them. A piece is lexed as if a token started where it does,
/// outside any comment or string and with no operand before it; the join
/// checks that against the piece before (the token after that piece's
/// last must start where this piece's first does, and `<` after an
/// operand must not have opened a vector literal). None when a check or
/// a piece after the first fails: then the whole text is lexed in one
/// piece, which also reports the first error where it is.
fn lex_in_pieces(text: &str, interner: &mut Interner, pieces: usize) -> Option<Lexed> {
    use rayon::prelude::*;
    let mut starts = vec![0];
    for k in 1..pieces {
        let from = (text.len() * k / pieces).max(*starts.last()?);
        let Some(nl) = memchr::memchr(b'\n', &text.as_bytes()[from..]) else {
            break;
        };
        if from + nl + 1 < text.len() {
            starts.push(from + nl + 1);
        }
    }
    starts.dedup();
    let ends: Vec<usize> = starts[1..].iter().copied().chain([usize::MAX]).collect();
    let (first, rest) = rayon::join(
        || lex_piece(text, 0, ends[0], interner),
        || {
            starts[1..]
                .par_iter()
                .zip(&ends[1..])
                .map(|(&from, &stop)| {
                    let mut symbols = Interner::default();
                    let (lexed, next) = lex_piece(text, from, stop, &mut symbols).ok()?;
                    Some(Piece { lexed, symbols, next })
                })
                .collect::<Option<Vec<Piece>>>()
        },
    );
    let (mut out, mut next) = first.ok()?;
    let rest = rest?;
    let total: usize = rest.iter().map(|p| p.lexed.tokens.len()).sum();
    out.tokens.reserve_exact(total + 1);
    for piece in rest {
        let first_start = piece.lexed.tokens.first().map_or(piece.next, |t| t.start);
        let vector_after_operand = matches!(piece.lexed.tokens.first(), Some(t) if matches!(t.kind, TokenKind::Vector { .. }))
            && out.tokens.last().is_some_and(|t| ends_operand(t.kind));
        if first_start != next || vector_after_operand {
            return None;
        }
        let symbols: Vec<Sym> = (0..piece.symbols.len())
            .map(|i| interner.intern(piece.symbols.name(Sym(i as u32))))
            .collect();
        let (strings, values) = (out.strings.len() as u32, out.values.len() as u32);
        out.tokens.par_extend(piece.lexed.tokens.par_iter().map(|t| Token {
            kind: match t.kind {
                TokenKind::Ident(s) => TokenKind::Ident(symbols[s.0 as usize]),
                TokenKind::Str(i) => TokenKind::Str(i + strings),
                TokenKind::Vector { at, n } => TokenKind::Vector { at: at + values, n },
                TokenKind::Number { at } => TokenKind::Number { at: at + values },
                k => k,
            },
            ..*t
        }));
        out.strings.extend(piece.lexed.strings);
        out.values.par_extend(piece.lexed.values.par_iter().copied());
        next = piece.next;
    }
    out.tokens.push(Token {
        kind: TokenKind::Eof,
        start: next,
        end: next,
    });
    out.tokens.shrink_to_fit();
    out.values.shrink_to_fit();
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(src: &str) -> Vec<TokenKind> {
        let mut i = Interner::default();
        lex(src, &mut i).unwrap().tokens.into_iter().map(|t| t.kind).collect()
    }

    /// The values of the number tokens a source lexes into, None for
    /// other tokens (`Eof` included).
    fn numbers(src: &str) -> Vec<Option<f64>> {
        let mut i = Interner::default();
        let l = lex(src, &mut i).unwrap();
        l.tokens
            .iter()
            .map(|t| match t.kind {
                TokenKind::Number { at } => Some(l.number(at)),
                _ => None,
            })
            .collect()
    }

    /// The vectors a source lexes into, or None where a token is not one.
    fn vectors(src: &str) -> Vec<Option<Vec<f64>>> {
        let mut i = Interner::default();
        let l = lex(src, &mut i).unwrap();
        l.tokens
            .iter()
            .filter(|t| t.kind != TokenKind::Eof)
            .map(|t| match t.kind {
                TokenKind::Vector { at, n } => Some(l.vector(at, n).to_vec()),
                _ => None,
            })
            .collect()
    }

    /// Lexes `text` in `pieces` pieces and in one, and checks that both
    /// give the same tokens, tables and symbols; whether the pieces were
    /// joined (rather than the text lexed again in one piece).
    fn same_in_pieces(text: &str, pieces: usize) -> bool {
        let mut one = Interner::default();
        let whole = lex_whole(text, &mut one);
        let mut many = Interner::default();
        let joined = lex_in_pieces(text, &mut many, pieces);
        let split = lex_in(text, &mut many, pieces);
        match (&whole, &split) {
            (Ok(a), Ok(b)) => {
                assert_eq!(a.tokens, b.tokens, "{text:?} in {pieces}");
                assert_eq!(a.strings, b.strings, "{text:?} in {pieces}");
                assert_eq!(a.values, b.values, "{text:?} in {pieces}");
            }
            (Err(a), Err(b)) => assert_eq!(a, b, "{text:?} in {pieces}"),
            _ => panic!("{text:?} in {pieces}: one fails, the other not"),
        }
        assert_eq!(one.len(), many.len());
        for k in 0..one.len() as u32 {
            assert_eq!(one.name(Sym(k)), many.name(Sym(k)));
        }
        joined.is_some()
    }

    #[test]
    fn a_text_lexed_in_pieces_gives_the_tokens_of_one_piece() {
        // Lines that leave a line start inside a comment, a string or a
        // vector literal, or put `<` after an operand.
        let lines = [
            "#declare A = <1,\n2, 3>;\n",
            "/* a\n b */ x\n",
            "/* /* nested\n */ still\n */ y\n",
            "\"two\nlines\" z\n",
            "A\n<1, 2>\n",
            "f(1)\n<3,4>\n",
            "B[2]\n< 1, 2 >\n",
            "\"s\"\n<1,1>\n",
            "// note <1,2>\n",
            "  \n",
            "sphere { <0,0,0>, 1 pigment { rgb <1, 0.5, 0.25> } }\n",
            "#declare Thing_2 = 1.5e3 + .5;\n",
            "3\n",
        ];
        let mut seed = 7u32;
        let mut joined = 0;
        for round in 0..400 {
            let mut text = String::new();
            for _ in 0..2 + round % 30 {
                seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
                text.push_str(lines[(seed >> 16) as usize % lines.len()]);
            }
            for pieces in 2..6 {
                joined += usize::from(same_in_pieces(&text, pieces));
            }
        }
        assert!(joined > 400, "pieces joined only {joined} times of 1600");
    }

    #[test]
    fn errors_in_pieces_are_the_errors_of_one_piece() {
        for text in [
            "a\nb\n\"open\nc\nd\n",
            "a\n/* open\nb\nc\n",
            "a\nb\n\u{1}\nc\n",
            "\u{1}\na\nb\n\"open\n",
        ] {
            for pieces in 2..5 {
                same_in_pieces(text, pieces);
            }
        }
    }

    #[test]
    fn plain_vector_literals_are_one_token() {
        assert_eq!(
            vectors("<1, -2.5, +3e1> ,<0.5,1>"),
            vec![Some(vec![1.0, -2.5, 30.0]), None, Some(vec![0.5, 1.0])]
        );
        assert_eq!(
            vectors("<1,2,3,4,5>\n<- 7 ,\n 8>"),
            vec![Some(vec![1.0, 2.0, 3.0, 4.0, 5.0]), Some(vec![-7.0, 8.0])]
        );
        let mut i = Interner::default();
        let l = lex("x <1, 2, 3>", &mut i).unwrap();
        assert_eq!(l.tokens[1].start, 2, "the token spans the literal");
        assert_eq!(l.tokens[1].end, 11);
    }

    #[test]
    fn other_vector_literals_stay_ordinary_tokens() {
        for src in [
            "<1, 2, 3, 4, 5, 6>",
            "<1, 2 /* c */, 3>",
            "<1, 2*2, 3>",
            "<1, --2, 3>",
            "<1, a, 3>",
            "<1>",
            "<1, 2, 3",
            "<1, 2x, 3>",
        ] {
            assert!(
                !kinds(src).iter().any(|k| matches!(k, TokenKind::Vector { .. })),
                "{src} folded"
            );
        }
        // After an operand '<' may compare, so nothing is folded there.
        for src in ["(a <1, 2>", "(1 <1, 2>", "(f(1) <1, 2>"] {
            assert!(
                !kinds(src).iter().any(|k| matches!(k, TokenKind::Vector { .. })),
                "{src} folded"
            );
        }
    }

    #[test]
    fn numbers_follow_povray_rules() {
        assert_eq!(
            numbers("1. .5 007 2.e3 1E-3 1e 1e+"),
            [1.0, 0.5, 7.0, 2000.0, 0.001, 1.0, 1.0]
                .map(Some)
                .into_iter()
                .chain([None])
                .collect::<Vec<_>>()
        );
        let mut i = Interner::default();
        let err = lex("1.5.2", &mut i).err().unwrap();
        assert_eq!(err.message, "Unexpected additional '.' in floating-point number");
        assert_eq!(err.offset, 3);
    }

    #[test]
    fn numbers_read_from_their_digits_equal_the_standard_parse() {
        // Many digits, long fractions, and values on both sides of 2^53.
        let mut texts: Vec<String> = [
            "0.1",
            "0.2483",
            "4.9800",
            "123456789.123456789",
            "9007199254740993",
            "9007199254740992",
            "0.30000000000000004",
            "1.0000000000000000000000001",
            "12345678901234567890123",
            ".000000000000000000000001",
            "7.",
            "000123.4500",
            "99999999999999999999",
            "1844674407370955161.6",
            "18446744073709551616",
            "9999999999999999999",
        ]
        .map(String::from)
        .to_vec();
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let digits = format!("{}", x % 10_u64.pow(1 + (x >> 59) as u32 % 18));
            let cut = (x >> 40) as usize % (digits.len() + 1);
            texts.push(format!("{}.{}", &digits[..cut], &digits[cut..]));
        }
        for t in &texts {
            let want: f64 = t.parse().unwrap();
            assert_eq!(numbers(t)[0], Some(want), "{t}");
            assert_eq!(vectors(&format!("<{t}, -{t}>"))[0], Some(vec![want, -want]), "{t}");
        }
    }

    #[test]
    fn a_dot_after_digits_belongs_to_the_number() {
        let k = kinds("1.x V.x");
        assert_eq!(numbers("1.x V.x")[0], Some(1.0));
        assert_eq!(k[1], TokenKind::Keyword(Keyword::X));
        assert_eq!(k[3], TokenKind::Punct(Punct::Dot));
    }

    #[test]
    fn block_comments_nest() {
        assert_eq!(numbers("/* a /* b */ c */ 1"), vec![Some(1.0), None]);
        let mut i = Interner::default();
        assert!(lex("/* a /* b */", &mut i).is_err());
    }

    #[test]
    fn strings_keep_escapes_raw() {
        let mut i = Interner::default();
        let l = lex(r#""a\"b\n" "c""#, &mut i).unwrap();
        assert_eq!(l.strings, vec![r#"a\"b\n"#.to_string(), "c".to_string()]);
    }

    #[test]
    fn two_character_operators() {
        use Punct::*;
        let k = kinds("<= >= != < >");
        assert_eq!(k[..5], [Le, Ge, Ne, Lt, Gt].map(TokenKind::Punct));
    }

    #[test]
    fn illegal_bytes_are_named_in_hex() {
        let mut i = Interner::default();
        let err = lex("sphere é", &mut i).err().unwrap();
        assert_eq!(err.message, "Illegal character in input file, value is c3.");
        assert_eq!(err.offset, 7);
    }

    #[test]
    fn colour_synonyms_share_a_keyword() {
        assert_eq!(kinds("colour")[0], TokenKind::Keyword(Keyword::Color));
    }
}
