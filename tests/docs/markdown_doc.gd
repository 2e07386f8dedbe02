extends RefCounted
## One Markdown file read for the docs check (tests/docs/test_docs.gd): its fenced code blocks,
## inline code spans, links, emphasised terms, tables and headings, each with its line.
##
## Only what the check needs of CommonMark: fences of three or more backticks (indented ones in
## list items too), code spans of one or two backticks (over line breaks inside a paragraph),
## [code][text](target)[/code] links, [code]**bold**[/code] and [code]*italic*[/code] terms,
## pipe tables and ATX headings. A comment [code]<!-- docs: … -->[/code] marks the element after
## it (see docs/DESIGN.md, "Checked docs"). Lines are 1-based.


## A fenced code block.
class Block:
	## The info string after the opening fence ("gdscript", "sh", "" …).
	var info := ""
	## The fence's line.
	var line := 0
	## The code, one entry per line (the fence's indentation removed).
	var code: PackedStringArray = []
	## The marker comment right before the fence ("" when none): "fragment …", "outline".
	var marker := ""
	## The lines of the marker comment after its first one (a fragment's stub declarations).
	var marker_body: PackedStringArray = []

	## The language: the first word of the info string, lower case.
	func language() -> String:
		var words := info.strip_edges().split(" ", false)
		return "" if words.is_empty() else words[0].to_lower()


## An inline code span, or a link, or an emphasised term.
class Span:
	## The text between the backticks (or the link's target, or the term).
	var text := ""
	## Its line.
	var line := 0
	## The paragraph, list item, table row or heading it is in (an index, per file).
	var block := 0
	## The section it is in: the index of the heading above it (0 before any).
	var section := 0
	## The sentence around it, code spans included (what the claim rules read).
	var sentence := ""
	## The text of its block between the previous span and this one.
	var before := ""
	## Where it starts in its block's text.
	var offset := 0

	func _init(with_text: String, at_line: int, in_block: int, in_section: int) -> void:
		text = with_text
		line = at_line
		block = in_block
		section = in_section


## A pipe table.
class Table:
	## The header row's cells.
	var header: PackedStringArray = []
	## The header's line.
	var line := 0
	## Every row after the separator: its cells.
	var rows: Array[PackedStringArray] = []
	## Every row's line.
	var row_lines: PackedInt32Array = []
	## The marker comment right before the table ("" when none).
	var marker := ""


## A paragraph, list item, table row or heading: its text (lines joined by "\n").
class TextBlock:
	var text := ""
	var line := 0
	var section := 0
	## The marker comment right before it ("" when none).
	var marker := ""


## The file's path as the messages name it (relative to the project, e.g. "docs/USING.md").
var path := ""
## The fenced code blocks.
var blocks: Array[Block] = []
## The inline code spans.
var spans: Array[Span] = []
## The links' targets ([code][…](target)[/code] and images).
var links: Array[Span] = []
## The bold and italic terms (not those holding a code span).
var emphasis: Array[Span] = []
## The tables.
var tables: Array[Table] = []
## The paragraphs, list items, table rows and headings.
var text_blocks: Array[TextBlock] = []
## The headings' anchors (GitHub's slugs).
var anchors: PackedStringArray = []

var _link := RegEx.create_from_string("!?\\[([^\\]]*)\\]\\(([^)\\s]+)\\)")
var _bold := RegEx.create_from_string("\\*\\*([^*`]+)\\*\\*")
var _italic := RegEx.create_from_string("(?<![*\\w])\\*([^*`\\s][^*`]*)\\*(?![*\\w])")
var _list_item := RegEx.create_from_string("^\\s*([-*+]|\\d+\\.)\\s")
var _marker := RegEx.create_from_string("^\\s*<!--\\s*docs:\\s*(.*?)\\s*(-->)?\\s*$")


func _init(file_path: String, text: String) -> void:
	path = file_path
	_parse(text.split("\n"))


## GitHub's anchor for a heading's text: lower case, punctuation dropped, spaces → "-".
static func slug(heading: String) -> String:
	var kept := ""
	for character in heading.strip_edges().to_lower():
		if character == " ":
			kept += "-"
		elif character == "-" or character == "_" or _is_word(character):
			kept += character
	return kept


static func _is_word(character: String) -> bool:
	var code := character.unicode_at(0)
	return (
		(code >= 48 and code <= 57)
		or (code >= 97 and code <= 122)
		or (code > 127 and character.to_lower() == character and character.to_upper() != character)
	)


## How many line breaks [param text] has before [param index] (String.count's "to" of 0 means
## the end).
static func lines_before(text: String, index: int) -> int:
	return text.substr(0, index).count("\n")


## The text with every code span's content blanked out (same length), so that punctuation
## inside code does not end a sentence and emphasis inside code is not read.
static func mask_code(text: String) -> String:
	var result := text
	var index := 0
	while index < result.length():
		if result[index] != "`":
			index += 1
			continue
		var ticks := 1
		while index + ticks < result.length() and result[index + ticks] == "`":
			ticks += 1
		var fence := "`".repeat(ticks)
		var close := result.find(fence, index + ticks)
		if close < 0:
			break
		var inner := result.substr(index + ticks, close - index - ticks)
		var blank := ""
		for character in inner:
			blank += "\n" if character == "\n" else "x"
		result = result.substr(0, index + ticks) + blank + result.substr(close)
		index = close + ticks
	return result


func _parse(lines: PackedStringArray) -> void:
	var section := 0
	var pending_marker := ""
	var pending_body := PackedStringArray()
	var paragraph: TextBlock = null
	var table: Table = null
	var index := 0
	while index < lines.size():
		var raw := lines[index]
		var stripped := raw.strip_edges()
		var number := index + 1
		# A marker comment (one line, or up to its "-->").
		var found := _marker.search(raw)
		if found != null:
			paragraph = _close(paragraph)
			table = null
			pending_marker = found.get_string(1).strip_edges()
			pending_body = PackedStringArray()
			if found.get_string(2).is_empty():
				index += 1
				while index < lines.size() and not lines[index].strip_edges().begins_with("-->"):
					if lines[index].strip_edges().ends_with("-->"):
						pending_body.append(lines[index].strip_edges().trim_suffix("-->"))
						break
					pending_body.append(lines[index])
					index += 1
			index += 1
			continue
		if stripped.begins_with("```"):
			paragraph = _close(paragraph)
			table = null
			index = _read_fence(lines, index, pending_marker, pending_body)
			pending_marker = ""
			continue
		if stripped.is_empty():
			paragraph = _close(paragraph)
			table = null
			index += 1
			continue
		if stripped.begins_with("#"):
			paragraph = _close(paragraph)
			table = null
			section += 1
			var heading := stripped.lstrip("#").strip_edges()
			anchors.append(slug(heading.replace("`", "")))
			_add_block(heading, number, section, "")
			index += 1
			continue
		if stripped.begins_with("|"):
			paragraph = _close(paragraph)
			table = _read_table_row(table, stripped, number, section, pending_marker)
			pending_marker = ""
			index += 1
			continue
		table = null
		if paragraph == null or _list_item.search(raw) != null:
			paragraph = _close(paragraph)
			paragraph = TextBlock.new()
			paragraph.line = number
			paragraph.section = section
			paragraph.marker = pending_marker
			pending_marker = ""
			paragraph.text = raw
		else:
			paragraph.text += "\n" + raw
		index += 1
	_close(paragraph)


func _read_fence(
	lines: PackedStringArray, start: int, marker: String, marker_body: PackedStringArray
) -> int:
	var opening := lines[start]
	var indent := opening.length() - opening.lstrip(" ").length()
	var block := Block.new()
	block.line = start + 1
	block.info = opening.strip_edges().trim_prefix("```").strip_edges()
	block.marker = marker
	block.marker_body = marker_body
	var index := start + 1
	while index < lines.size() and lines[index].strip_edges() != "```":
		var line := lines[index]
		var lead := mini(indent, line.length() - line.lstrip(" ").length())
		block.code.append(line.substr(lead))
		index += 1
	blocks.append(block)
	return index + 1


func _read_table_row(
	table: Table, stripped: String, number: int, section: int, marker: String
) -> Table:
	var cells := split_row(stripped)
	if table == null:
		table = Table.new()
		table.header = cells
		table.line = number
		table.marker = marker
		tables.append(table)
		_add_block(stripped, number, section, marker)
		return table
	var is_separator := true
	for cell in cells:
		if not cell.replace("-", "").replace(":", "").strip_edges().is_empty():
			is_separator = false
	if not is_separator:
		table.rows.append(cells)
		table.row_lines.append(number)
		_add_block(stripped, number, section, "")
	return table


## The cells of a table row (pipes inside code spans do not split).
static func split_row(row: String) -> PackedStringArray:
	var masked := mask_code(row)
	var cells := PackedStringArray()
	var start := 0
	for position in masked.length():
		if masked[position] == "|":
			cells.append(row.substr(start, position - start).strip_edges())
			start = position + 1
	cells.append(row.substr(start).strip_edges())
	# The leading and trailing pipes leave an empty cell at each end.
	if cells.size() > 0 and cells[0].is_empty():
		cells.remove_at(0)
	if cells.size() > 0 and cells[cells.size() - 1].is_empty():
		cells.remove_at(cells.size() - 1)
	return cells


func _close(paragraph: TextBlock) -> TextBlock:
	if paragraph != null:
		_add_block(paragraph.text, paragraph.line, paragraph.section, paragraph.marker)
	return null


func _add_block(text: String, line: int, section: int, marker: String) -> void:
	var block := TextBlock.new()
	block.text = text
	block.line = line
	block.section = section
	block.marker = marker
	var block_index := text_blocks.size()
	text_blocks.append(block)
	var masked := mask_code(text)
	var previous_end := 0
	var index := 0
	while index < text.length():
		if text[index] != "`":
			index += 1
			continue
		var ticks := 1
		while index + ticks < text.length() and text[index + ticks] == "`":
			ticks += 1
		var close := text.find("`".repeat(ticks), index + ticks)
		if close < 0:
			break
		var inner := text.substr(index + ticks, close - index - ticks).replace("\n", " ")
		var span := Span.new(
			inner.strip_edges(), line + lines_before(text, index), block_index, section
		)
		span.sentence = _sentence(text, masked, index)
		span.before = text.substr(previous_end, index - previous_end)
		span.offset = index
		spans.append(span)
		previous_end = close + ticks
		index = close + ticks
	for found in _link.search_all(masked):
		var target := text.substr(found.get_start(2), found.get_end(2) - found.get_start(2))
		var link := Span.new(
			target, line + lines_before(text, found.get_start()), block_index, section
		)
		link.sentence = _sentence(text, masked, found.get_start())
		links.append(link)
	for pattern: RegEx in [_bold, _italic]:
		for found in pattern.search_all(masked):
			var term := Span.new(
				found.get_string(1).replace("\n", " "),
				line + lines_before(text, found.get_start()),
				block_index,
				section
			)
			term.sentence = _sentence(text, masked, found.get_start())
			term.before = masked.substr(0, found.get_start())
			emphasis.append(term)


## The sentence of [param text] around [param at]: from after the previous ". " (or "; ", or a
## line that starts a list item) to the next one. [param masked] is the text with code blanked.
static func _sentence(text: String, masked: String, at: int) -> String:
	var start := 0
	var end := text.length()
	for separator: String in [". ", ".\n", "; ", ";\n", "? ", "! "]:
		var before := masked.rfind(separator, at)
		if before >= 0 and before + separator.length() > start:
			start = before + separator.length()
		var after := masked.find(separator, at)
		if after >= 0 and after + 1 < end:
			end = after + 1
	return text.substr(start, end - start).replace("\n", " ")
