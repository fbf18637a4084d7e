<?xml version="1.0"?>
<!-- Maps the XML namespace schema that xtce-1.2.xsd imports to the local copy (no network). -->
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
  <system systemId="http://www.w3.org/2001/03/xml.xsd" uri="xml.xsd"/>
  <uri name="http://www.w3.org/2001/03/xml.xsd" uri="xml.xsd"/>
</catalog>
