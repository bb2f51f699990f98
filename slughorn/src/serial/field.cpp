#include "serial/field.hpp"

#include <cmath>

#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

namespace {

// Longest excerpt of a bad value quoted in an error.
constexpr std::size_t MAX_QUOTED = 40;

} // namespace

std::string describe(const Json& value) {
	std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);

	if(text.size() > MAX_QUOTED) text = text.substr(0, MAX_QUOTED) + "...";

	return text;
}

Field Field::operator[](const char* key) const {
	if(!_value->is_object()) fail("is " + describe(*_value) + ", not an object");

	const auto it = _value->find(key);

	if(it == _value->end()) Field(*_value, *this, key, 0).fail("is missing");

	return Field(*it, *this, key, 0);
}

Field Field::at(std::size_t index) const {
	if(index >= size()) fail("has no element " + std::to_string(index));

	return Field((*_value)[index], *this, nullptr, index);
}

bool Field::has(const char* key) const {
	return _value->is_object() && _value->contains(key);
}

std::size_t Field::size(std::size_t max) const {
	if(!_value->is_array()) fail("is " + describe(*_value) + ", not an array");
	if(_value->size() > max) fail("has " + std::to_string(_value->size()) + " elements, more than " + std::to_string(max));

	return _value->size();
}

uint32_t Field::u32(uint32_t max) const {
	const bool negative = _value->is_number_integer() && !_value->is_number_unsigned() && _value->get<int64_t>() < 0;

	if(!_value->is_number_integer() || negative || _value->get<uint64_t>() > max)
		fail("is " + describe(*_value) + ", not an integer in [0, " + std::to_string(max) + "]");

	return static_cast<uint32_t>(_value->get<uint64_t>());
}

slug_t Field::f32() const {
	if(!_value->is_number()) fail("is " + describe(*_value) + ", not a number");

	const slug_t value = cv(_value->get<double>());

	if(!std::isfinite(value)) fail("is " + describe(*_value) + ", not a finite single-precision number");

	return value;
}

bool Field::boolean() const {
	if(!_value->is_boolean()) fail("is " + describe(*_value) + ", not true or false");

	return _value->get<bool>();
}

const std::string& Field::str() const {
	if(!_value->is_string()) fail("is " + describe(*_value) + ", not a string");

	return _value->get_ref<const std::string&>();
}

Key Field::key() const {
	const std::string& type = (*this)["type"].str();

	if(type == "codepoint") return Key((*this)["value"].u32());
	if(type == "name") return Key((*this)["value"].str());

	(*this)["type"].fail("is '" + type + "', not 'codepoint' or 'name'");
}

std::string Field::path() const {
	if(!_parent) return {};

	std::string up = _parent->path();

	if(_key) return up.empty() ? std::string(_key) : up + "." + _key;

	return up + "[" + std::to_string(_index) + "]";
}

void Field::fail(const std::string& problem) const {
	throw ReadError(*_source, path(), problem);
}

} // namespace slughorn::serial::detail
