#include "imaging/itk_raw_io.h"

#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkGDCMImageIO.h>
#include <itkGDCMImageIOFactory.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImageSeriesWriter.h>
#include <itkMetaDataObject.h>
#include <itkImageSeriesReader.h>
#include <itkMetaImageIOFactory.h>
#include <itkNiftiImageIOFactory.h>
#include <itkNrrdImageIOFactory.h>
#include <itkPNGImageIOFactory.h>
#include <itkRGBPixel.h>
#include <itkVector.h>

#include <cstring>
#include <mutex>

#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <zlib.h>

#include "core/atomic_output.h"
#include "core/error.h"

namespace pneuma::imaging::detail {
namespace fs = std::filesystem;

namespace {

void register_factories() {
  static std::once_flag once;
  std::call_once(once, [] {
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::PNGImageIOFactory::RegisterOneFactory();
    itk::GDCMImageIOFactory::RegisterOneFactory();
  });
}

// A gzip file is read whole once and its CRC checked: ITK's NIfTI reader stops after the last
// voxel and never reaches the checksum, so a corrupted stream could decode to wrong labels.
void verify_gzip(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name.size() < 3 || name.compare(name.size() - 3, 3, ".gz") != 0) return;
  gzFile gz = gzopen(file.string().c_str(), "rb");
  if (!gz) throw InputError(file.string() + ": cannot open the compressed file");
  std::vector<char> buffer(1 << 20);
  int got = 0;
  while ((got = gzread(gz, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) {
  }
  int code = Z_OK;
  std::string why = got < 0 ? gzerror(gz, &code) : "";
  if (why.rfind(file.string() + ": ", 0) == 0) why.erase(0, file.string().size() + 2);  // zlib repeats the name
  const int closed = gzclose_r(gz);
  if (got < 0 || closed != Z_OK)
    throw InputError(fmt::format("{}: the compressed data are damaged ({}): the file is truncated or corrupt", file.string(),
                                 !why.empty() ? why : closed == Z_BUF_ERROR ? "unexpected end of file" : "checksum or format error"));
}

template <typename Image>
void write_itk(const Image* image, const fs::path& file) {
  register_factories();
  AtomicOutput out(file);
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetInput(image);
  writer->SetFileName(out.temp_path().string());
  writer->SetUseCompression(true);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(fmt::format("{}: cannot write image: {}", file.string(), e.GetDescription()));
  }
  out.commit();
}

template <typename Pixel>
void write_typed(const RawGrid& g, const void* data, const fs::path& file) {
  using Image = itk::Image<Pixel, 3>;
  auto image = Image::New();
  typename Image::RegionType region;
  typename Image::SizeType size;
  typename Image::SpacingType spacing;
  typename Image::PointType origin;
  typename Image::DirectionType direction;
  for (int a = 0; a < 3; ++a) {
    size[a] = static_cast<itk::SizeValueType>(g.size[static_cast<std::size_t>(a)]);
    spacing[a] = g.spacing[static_cast<std::size_t>(a)];
    origin[a] = g.origin[static_cast<std::size_t>(a)];
    for (int b = 0; b < 3; ++b) direction[a][b] = g.direction[static_cast<std::size_t>(3 * a + b)];
  }
  region.SetSize(size);
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
  image->Allocate();
  std::memcpy(static_cast<void*>(image->GetBufferPointer()), data,
              image->GetLargestPossibleRegion().GetNumberOfPixels() * sizeof(Pixel));
  write_itk(image.GetPointer(), file);
}

template <typename Image>
RawImage raw_from_image(const Image* image, PixelKind kind) {
  using Pixel = typename Image::PixelType;
  RawImage out;
  out.kind = kind;
  out.components = 1;
  for (int a = 0; a < 3; ++a) {
    out.grid.size[static_cast<std::size_t>(a)] = static_cast<int>(image->GetLargestPossibleRegion().GetSize()[a]);
    out.grid.spacing[static_cast<std::size_t>(a)] = image->GetSpacing()[a];
    out.grid.origin[static_cast<std::size_t>(a)] = image->GetOrigin()[a];
    for (int b = 0; b < 3; ++b) out.grid.direction[static_cast<std::size_t>(3 * a + b)] = image->GetDirection()[a][b];
  }
  const std::size_t bytes = image->GetLargestPossibleRegion().GetNumberOfPixels() * sizeof(Pixel);
  out.bytes.resize(bytes);
  std::memcpy(out.bytes.data(), static_cast<const void*>(image->GetBufferPointer()), bytes);
  return out;
}

template <typename Pixel>
RawImage read_series(const fs::path& dir, PixelKind kind) {
  using Image = itk::Image<Pixel, 3>;
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetUseSeriesDetails(true);
  names->SetDirectory(dir.string());
  const auto& uids = names->GetSeriesUIDs();
  if (uids.empty()) throw InputError(dir.string() + ": no DICOM series in this folder");
  auto reader = itk::ImageSeriesReader<Image>::New();
  auto dicom = itk::GDCMImageIO::New();
  reader->SetImageIO(dicom);
  reader->SetFileNames(names->GetFileNames(uids.front()));
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(fmt::format("{}: cannot read the DICOM series: {}", dir.string(), e.GetDescription()));
  }
  // Only the pixels and the geometry leave this function: no patient fields.
  return raw_from_image(reader->GetOutput(), kind);
}

template <typename Pixel>
RawImage read_file_as(const fs::path& file, PixelKind kind) {
  using Image = itk::Image<Pixel, 3>;
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetFileName(file.string());
  try {
    reader->Update();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(fmt::format("{}: cannot read image: {}", file.string(), e.GetDescription()));
  }
  return raw_from_image(reader->GetOutput(), kind);
}

template <typename Pixel>
RawImage read_typed(const fs::path& file, PixelKind kind, int components) {
  register_factories();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": no such file");
  verify_gzip(file);
  RawImage out = read_file_as<Pixel>(file, kind);
  out.components = components;
  return out;
}

}  // namespace

RawInfo probe_raw(const fs::path& file) {
  register_factories();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(file.string() + ": no such file");
  if (fs::is_directory(file, ec)) {
    RawInfo info;
    info.dimension = 3;
    info.components = 1;
    info.integer = true;
    info.component_type = "dicom";
    return info;
  }
  verify_gzip(file);
  auto io = itk::ImageIOFactory::CreateImageIO(file.string().c_str(), itk::CommonEnums::IOFileMode::ReadMode);
  if (!io) throw InputError(file.string() + ": not an image format Pneuma reads (NIfTI, NRRD, MetaImage, or a DICOM folder)");
  io->SetFileName(file.string());
  try {
    io->ReadImageInformation();
  } catch (const itk::ExceptionObject& e) {
    throw InputError(fmt::format("{}: cannot read the image header: {}", file.string(), e.GetDescription()));
  }
  // As the header says it, before ITK's reader makes it positive by flipping the axis: a
  // negative spacing would silently mirror the patient.
  for (unsigned a = 0; a < io->GetNumberOfDimensions(); ++a)
    if (!(io->GetSpacing(a) > 0) || !std::isfinite(io->GetSpacing(a)))
      throw InputError(fmt::format("{}: voxel spacing {} mm along axis {} in the file's header; it must be positive (a reader would mirror or collapse the image)",
                                   file.string(), io->GetSpacing(a), a));
  RawInfo info;
  info.dimension = static_cast<int>(io->GetNumberOfDimensions());
  info.components = static_cast<int>(io->GetNumberOfComponents());
  const auto t = io->GetComponentType();
  using C = itk::IOComponentEnum;
  info.integer = t == C::UCHAR || t == C::CHAR || t == C::USHORT || t == C::SHORT || t == C::UINT || t == C::INT ||
                 t == C::ULONG || t == C::LONG || t == C::ULONGLONG || t == C::LONGLONG;
  info.component_type = itk::ImageIOBase::GetComponentTypeAsString(t);
  return info;
}

RawImage read_raw_converted(const fs::path& path, PixelKind kind) {
  register_factories();
  std::error_code ec;
  const bool series = fs::is_directory(path, ec);
  if (kind == PixelKind::Int32) return series ? read_series<std::int32_t>(path, kind) : read_file_as<std::int32_t>(path, kind);
  if (kind == PixelKind::Float32) return series ? read_series<float>(path, kind) : read_file_as<float>(path, kind);
  throw Error("internal: read_raw_converted takes Int32 or Float32");
}

void write_raw(const RawGrid& g, PixelKind kind, int components, const void* data, const fs::path& file) {
  if (components == 3) {
    if (kind != PixelKind::Float32) throw Error("internal: vector images are float");
    write_typed<itk::Vector<float, 3>>(g, data, file);
    return;
  }
  switch (kind) {
    case PixelKind::UInt8: write_typed<std::uint8_t>(g, data, file); break;
    case PixelKind::Int16: write_typed<std::int16_t>(g, data, file); break;
    case PixelKind::Int32: write_typed<std::int32_t>(g, data, file); break;
    case PixelKind::Float32: write_typed<float>(g, data, file); break;
  }
}

RawImage read_raw(const fs::path& file, PixelKind kind, int components) {
  if (components == 3) return read_typed<itk::Vector<float, 3>>(file, kind, 3);
  switch (kind) {
    case PixelKind::UInt8: return read_typed<std::uint8_t>(file, kind, 1);
    case PixelKind::Int16: return read_typed<std::int16_t>(file, kind, 1);
    case PixelKind::Int32: return read_typed<std::int32_t>(file, kind, 1);
    case PixelKind::Float32: return read_typed<float>(file, kind, 1);
  }
  throw Error("internal: pixel kind");
}

void write_dicom_series_raw(const RawGrid& g, const std::vector<std::int16_t>& hu, const fs::path& dir,
                            const std::vector<std::pair<std::string, std::string>>& tags) {
  register_factories();
  using Image3 = itk::Image<std::int16_t, 3>;
  using Image2 = itk::Image<std::int16_t, 2>;
  auto image = Image3::New();
  Image3::SizeType size;
  Image3::SpacingType spacing;
  Image3::PointType origin;
  for (unsigned a = 0; a < 3; ++a) size[a] = static_cast<itk::SizeValueType>(g.size[a]), spacing[a] = g.spacing[a], origin[a] = g.origin[a];
  image->SetRegions(Image3::RegionType(size));
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->Allocate();
  if (hu.size() != image->GetLargestPossibleRegion().GetNumberOfPixels()) throw Error("internal: DICOM pixels do not fill the grid");
  std::memcpy(image->GetBufferPointer(), hu.data(), hu.size() * sizeof(std::int16_t));
  fs::create_directories(dir);
  auto dicom = itk::GDCMImageIO::New();
  dicom->KeepOriginalUIDOn();
  std::vector<std::string> names;
  std::vector<itk::MetaDataDictionary*> dictionaries;
  std::vector<std::unique_ptr<itk::MetaDataDictionary>> owned;
  const std::string series_uid = "1.2.826.0.1.3680043.2.1125.7.1", study_uid = "1.2.826.0.1.3680043.2.1125.7.2";
  for (int k = 0; k < g.size[2]; ++k) {
    auto d = std::make_unique<itk::MetaDataDictionary>();
    for (const auto& [tag, value] : tags) itk::EncapsulateMetaData<std::string>(*d, tag, value);
    itk::EncapsulateMetaData<std::string>(*d, "0008|0060", "CT");
    itk::EncapsulateMetaData<std::string>(*d, "0028|0004", "MONOCHROME2");
    itk::EncapsulateMetaData<std::string>(*d, "0020|000d", study_uid);
    itk::EncapsulateMetaData<std::string>(*d, "0020|000e", series_uid);
    itk::EncapsulateMetaData<std::string>(*d, "0008|0018", series_uid + "." + std::to_string(k + 1));
    itk::EncapsulateMetaData<std::string>(*d, "0020|0013", std::to_string(k + 1));
    itk::EncapsulateMetaData<std::string>(*d, "0020|0037", "1\\0\\0\\0\\1\\0");
    itk::EncapsulateMetaData<std::string>(*d, "0020|0032", fmt::format("{}\\{}\\{}", g.origin[0], g.origin[1], g.origin[2] + k * g.spacing[2]));
    itk::EncapsulateMetaData<std::string>(*d, "0018|0050", fmt::format("{}", g.spacing[2]));
    itk::EncapsulateMetaData<std::string>(*d, "0028|0030", fmt::format("{}\\{}", g.spacing[1], g.spacing[0]));
    dictionaries.push_back(d.get());
    owned.push_back(std::move(d));
    names.push_back((dir / fmt::format("slice_{:04d}.dcm", k)).string());
  }
  auto writer = itk::ImageSeriesWriter<Image3, Image2>::New();
  writer->SetInput(image);
  writer->SetImageIO(dicom);
  writer->SetFileNames(names);
  writer->SetMetaDataDictionaryArray(&dictionaries);
  try {
    writer->Update();
  } catch (const itk::ExceptionObject& e) {
    throw Error(fmt::format("{}: cannot write the DICOM series: {}", dir.string(), e.GetDescription()));
  }
}

void write_png_rgb_raw(const std::uint8_t* rgb, int width, int height, const fs::path& file) {
  using Pixel = itk::RGBPixel<std::uint8_t>;
  using Image2 = itk::Image<Pixel, 2>;
  auto image = Image2::New();
  Image2::RegionType region;
  Image2::SizeType size;
  size[0] = static_cast<itk::SizeValueType>(width);
  size[1] = static_cast<itk::SizeValueType>(height);
  region.SetSize(size);
  image->SetRegions(region);
  image->Allocate();
  std::memcpy(static_cast<void*>(image->GetBufferPointer()), rgb, static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  write_itk(image.GetPointer(), file);
}

}  // namespace pneuma::imaging::detail
