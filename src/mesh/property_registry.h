/*
 * pcl_sgc - Surface reconstruction with Smart Growing Cells for PCL.
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace sgc {

/** \brief One named array of per-element values, without its value type: the
 * operations a mesh applies to all of its arrays at once. */
class PropertyArrayBase {
public:
  explicit PropertyArrayBase(std::string name) : name_(std::move(name)) {}
  virtual ~PropertyArrayBase() = default;

  const std::string&
  name() const
  {
    return name_;
  }
  virtual std::unique_ptr<PropertyArrayBase>
  clone() const = 0;
  /** \brief n elements; new ones hold the array's default value. */
  virtual void
  resize(std::size_t n) = 0;
  virtual void
  reserve(std::size_t n) = 0;
  /** \brief Element i moves to new_id[i] of an array of n elements; elements
   * whose new id is invalid (0xffffffff) are dropped. */
  virtual void
  permute(const std::vector<std::uint32_t>& new_id, std::size_t n) = 0;

protected:
  PropertyArrayBase(const PropertyArrayBase&) = default;

private:
  std::string name_;
};

/** \brief A named array of values of type T, one per element. */
template <class T>
class PropertyArray : public PropertyArrayBase {
public:
  PropertyArray(std::string name, T default_value, std::size_t n)
  : PropertyArrayBase(std::move(name)), default_(std::move(default_value)), values_(n, default_)
  {}

  std::unique_ptr<PropertyArrayBase>
  clone() const override
  {
    return std::make_unique<PropertyArray>(*this);
  }
  void
  resize(std::size_t n) override
  {
    values_.resize(n, default_);
  }
  void
  reserve(std::size_t n) override
  {
    values_.reserve(n);
  }
  void
  permute(const std::vector<std::uint32_t>& new_id, std::size_t n) override
  {
    std::vector<T> permuted(n, default_);
    for (std::size_t i = 0; i < new_id.size() && i < values_.size(); ++i)
      if (new_id[i] != 0xffffffffu)
        permuted[new_id[i]] = std::move(values_[i]);
    values_.swap(permuted);
  }
  std::vector<T>&
  values()
  {
    return values_;
  }
  const std::vector<T>&
  values() const
  {
    return values_;
  }

private:
  T default_;
  std::vector<T> values_;
};

/** \brief A typed handle on a PropertyArray, indexed by an id type with a
 * member idx (VertexId, ...). A default-constructed handle is invalid. A
 * handle stays valid while its array is registered with the same registry
 * object (until it is removed, or the registry is assigned to). */
template <class Key, class T>
class Property {
public:
  using reference = typename std::vector<T>::reference;
  using const_reference = typename std::vector<T>::const_reference;

  Property() = default;
  explicit Property(PropertyArray<T>* array) : array_(array) {}

  bool
  valid() const
  {
    return array_ != nullptr;
  }
  explicit operator bool() const { return valid(); }
  reference
  operator[](Key k)
  {
    return array_->values()[k.idx];
  }
  const_reference
  operator[](Key k) const
  {
    return array_->values()[k.idx];
  }
  /** \brief All values, indexed by Key::idx. */
  std::vector<T>&
  vector()
  {
    return array_->values();
  }
  const std::vector<T>&
  vector() const
  {
    return array_->values();
  }
  PropertyArray<T>*
  array() const
  {
    return array_;
  }

private:
  PropertyArray<T>* array_ = nullptr;
};

/** \brief The property arrays of one kind of element (e.g. a mesh's vertices),
 * all of the same size, grown, reserved and permuted together. Copying a
 * registry copies its arrays; handles refer to the arrays of the registry
 * they were taken from. */
class PropertyRegistry {
public:
  PropertyRegistry() = default;
  PropertyRegistry(const PropertyRegistry& other) : size_(other.size_)
  {
    arrays_.reserve(other.arrays_.size());
    for (const auto& a : other.arrays_)
      arrays_.push_back(a->clone());
  }
  PropertyRegistry(PropertyRegistry&&) noexcept = default;
  PropertyRegistry&
  operator=(const PropertyRegistry& other)
  {
    if (this != &other)
      *this = PropertyRegistry(other);
    return *this;
  }
  PropertyRegistry&
  operator=(PropertyRegistry&&) noexcept = default;
  ~PropertyRegistry() = default;

  /** \brief Registers an array of size() values, all default_value.
   * \return nullptr when an array of that name exists. */
  template <class T>
  PropertyArray<T>*
  add(const std::string& name, T default_value)
  {
    if (find(name) != arrays_.size())
      return nullptr;
    auto array = std::make_unique<PropertyArray<T>>(name, std::move(default_value), size_);
    PropertyArray<T>* raw = array.get();
    arrays_.push_back(std::move(array));
    return raw;
  }
  /** \brief The array of that name, nullptr when there is none or it does
   * not hold values of type T. */
  template <class T>
  PropertyArray<T>*
  get(const std::string& name) const
  {
    const std::size_t i = find(name);
    return i == arrays_.size() ? nullptr : dynamic_cast<PropertyArray<T>*>(arrays_[i].get());
  }
  bool
  contains(const std::string& name) const
  {
    return find(name) != arrays_.size();
  }
  /** \brief Unregisters (and frees) array; handles on it become invalid. */
  void
  remove(const PropertyArrayBase* array)
  {
    for (auto it = arrays_.begin(); it != arrays_.end(); ++it)
      if (it->get() == array) {
        arrays_.erase(it);
        return;
      }
  }
  std::size_t
  size() const
  {
    return size_;
  }
  std::size_t
  numArrays() const
  {
    return arrays_.size();
  }
  void
  resize(std::size_t n)
  {
    size_ = n;
    for (const auto& a : arrays_)
      a->resize(n);
  }
  void
  reserve(std::size_t n)
  {
    for (const auto& a : arrays_)
      a->reserve(n);
  }
  /** \brief See PropertyArrayBase::permute(). */
  void
  permute(const std::vector<std::uint32_t>& new_id, std::size_t n)
  {
    size_ = n;
    for (const auto& a : arrays_)
      a->permute(new_id, n);
  }

private:
  std::size_t
  find(const std::string& name) const
  {
    std::size_t i = 0;
    while (i < arrays_.size() && arrays_[i]->name() != name)
      ++i;
    return i;
  }

  std::vector<std::unique_ptr<PropertyArrayBase>> arrays_;
  std::size_t size_ = 0;
};

} // namespace sgc
} // namespace pcl
