<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T10:09:20.053053+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="5"/>
        <spider.circle-number value="1"/>
        <spider.space-radius value="206.3"/>
    </spider_network>

    <output>
        <output-file value="08.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="11.11"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.green.time value="32"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="actuated"/>
        <tls.layout value="incoming"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="166.90,196.20" convBoundary="0.00,0.00,373.20,392.41" origBoundary="-166.90,-196.20,206.30,196.20" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.09" shape="167.98,204.69 166.82,202.33 165.28,201.17 163.36,201.21 161.04,202.43"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="11.11" length="15.22" shape="167.98,204.69 166.52,201.20 164.51,197.94 162.03,195.02 159.16,192.55"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="11.11" length="17.18" shape="167.98,204.69 167.11,200.70 166.82,196.20 167.11,191.70 167.98,187.71"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="7.56" length="15.55" shape="167.98,204.69 167.20,200.27 168.17,197.12 170.87,195.23 175.30,194.60"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="5.93" length="9.09" shape="175.30,197.80 172.71,198.17 171.13,199.27 170.57,201.12 171.02,203.70"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="11.11" length="15.22" shape="175.30,197.80 171.54,198.11 167.81,199.02 164.27,200.47 161.04,202.43"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="11.11" length="17.18" shape="175.30,197.80 171.24,197.39 166.87,196.28 162.69,194.61 159.16,192.55"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="7.56" length="15.55" shape="175.30,197.80 170.87,197.17 168.17,195.28 167.20,192.13 167.98,187.71"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="5.93" length="9.09" shape="171.02,188.70 170.57,191.28 171.13,193.13 172.71,194.23 175.30,194.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="11.11" length="15.22" shape="171.02,188.70 170.15,192.38 169.86,196.20 170.15,200.02 171.02,203.70"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="11.11" length="17.18" shape="171.02,188.70 169.38,192.44 166.97,196.25 164.09,199.72 161.04,202.43"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="7.56" length="15.55" shape="171.02,188.70 169.05,192.72 166.42,194.71 163.12,194.65 159.16,192.55"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.93" length="9.09" shape="161.04,189.97 163.36,191.19 165.28,191.23 166.82,190.07 167.98,187.71"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="11.11" length="15.22" shape="161.04,189.97 164.27,191.93 167.81,193.38 171.54,194.29 175.30,194.60"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="11.11" length="17.18" shape="161.04,189.97 164.09,192.68 166.97,196.15 169.38,199.96 171.02,203.70"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="7.56" length="15.55" shape="161.04,189.97 164.26,193.08 165.33,196.20 164.26,199.32 161.04,202.43"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="5.93" length="9.09" shape="159.16,199.85 161.04,198.02 161.67,196.20 161.04,194.38 159.16,192.55"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="11.11" length="15.22" shape="159.16,199.85 162.03,197.38 164.51,194.46 166.52,191.20 167.98,187.71"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="11.11" length="17.18" shape="159.16,199.85 162.69,197.79 166.87,196.12 171.24,195.01 175.30,194.60"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="7.56" length="15.55" shape="159.16,199.85 163.12,197.75 166.42,197.69 169.05,199.68 171.02,203.70"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.71" length="19.95" shape="368.45,186.94 370.97,191.57 371.81,196.20 370.97,200.83 368.45,205.46"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="7.38" length="8.16" shape="368.45,186.94 371.06,191.69 371.02,194.43"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="7.38" length="9.47" shape="371.02,194.43 371.01,195.09 368.30,197.12 362.92,197.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="5.57" length="9.38" shape="362.92,194.60 365.78,194.24 367.23,193.16 367.25,191.35 365.86,188.82"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="7.38" length="17.63" shape="362.92,194.60 368.30,195.28 371.01,197.31 371.06,200.71 368.45,205.46"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="5.57" length="9.38" shape="365.86,203.58 367.25,201.05 367.23,199.24 365.78,198.16 362.92,197.80"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="9.61" length="15.90" shape="365.86,203.58 367.87,199.89 368.54,196.20 367.87,192.51 365.86,188.82"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="10.71" length="19.95" shape="237.99,385.03 234.36,388.86 230.22,391.09 225.56,391.72 220.38,390.75"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="7.38" length="8.16" shape="237.99,385.03 234.28,388.99 231.66,389.79"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="7.38" length="9.47" shape="231.66,389.79 231.03,389.99 228.26,388.03 225.95,383.13"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="5.57" length="9.38" shape="228.99,382.14 230.22,384.75 231.70,385.79 233.42,385.26 235.40,383.15"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="7.38" length="17.63" shape="228.99,382.14 230.01,387.46 228.91,390.67 225.70,391.77 220.38,390.75"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="5.57" length="9.38" shape="221.37,387.71 224.20,388.25 225.91,387.67 226.49,385.96 225.95,383.13"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="9.61" length="15.90" shape="221.37,387.71 225.50,388.48 229.21,387.98 232.51,386.20 235.40,383.15"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="10.71" length="19.95" shape="9.28,322.16 4.52,319.90 1.12,316.65 -0.92,312.41 -1.60,307.18"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="7.38" length="8.16" shape="9.28,322.16 4.38,319.85 2.80,317.61"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="7.38" length="9.47" shape="2.80,317.61 2.42,317.08 3.42,313.83 7.38,310.12"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="5.57" length="9.38" shape="9.26,312.71 7.15,314.69 6.62,316.41 7.66,317.89 10.27,319.12"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="7.38" length="17.63" shape="9.26,312.71 4.51,315.32 1.11,315.27 -0.92,312.56 -1.60,307.18"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="5.57" length="9.38" shape="1.60,307.18 1.96,310.04 3.04,311.49 4.85,311.51 7.38,310.12"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="9.61" length="15.90" shape="1.60,307.18 2.14,311.34 3.77,314.72 6.48,317.31 10.27,319.12"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="10.71" length="19.95" shape="-1.60,85.22 -0.92,79.99 1.12,75.75 4.52,72.50 9.28,70.24"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="7.38" length="8.16" shape="-1.60,85.22 -0.92,79.84 0.72,77.65"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="7.38" length="9.47" shape="0.72,77.65 1.11,77.13 4.51,77.08 9.26,79.69"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="5.57" length="9.38" shape="7.38,82.28 4.85,80.89 3.04,80.91 1.96,82.36 1.60,85.22"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="7.38" length="17.63" shape="7.38,82.28 3.42,78.57 2.42,75.32 4.38,72.55 9.28,70.24"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="5.57" length="9.38" shape="10.27,73.28 7.66,74.51 6.62,75.99 7.15,77.71 9.26,79.69"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="9.61" length="15.90" shape="10.27,73.28 6.48,75.09 3.77,77.68 2.14,81.06 1.60,85.22"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="235.40,9.26 233.42,7.15 231.70,6.62 230.22,7.66 228.99,10.27"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="9.61" length="15.90" shape="235.40,9.26 232.51,6.21 229.21,4.43 225.50,3.93 221.37,4.70"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="10.71" length="19.95" shape="220.38,1.65 225.56,0.69 230.22,1.32 234.36,3.55 237.99,7.38"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="7.38" length="8.16" shape="220.38,1.65 225.70,0.64 228.29,1.52"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="7.38" length="9.47" shape="228.29,1.52 228.91,1.74 230.01,4.95 228.99,10.27"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="5.57" length="9.38" shape="225.95,9.28 226.49,6.45 225.91,4.74 224.20,4.16 221.37,4.70"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="7.38" length="17.63" shape="225.95,9.28 228.26,4.38 231.03,2.42 234.28,3.42 237.99,7.38"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="11.11" length="187.62" shape="175.30,194.60 362.92,194.60"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="11.11" length="187.62" shape="171.02,203.70 228.99,382.14"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="11.11" length="187.61" shape="161.04,202.43 9.26,312.71"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="11.11" length="187.61" shape="159.16,192.55 7.38,82.28"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="11.11" length="187.61" shape="167.98,187.71 225.95,9.28"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="11.11" length="187.62" shape="362.92,197.80 175.30,197.80"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="11.11" length="221.97" shape="368.45,205.46 237.99,385.03"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="11.11" length="221.96" shape="365.86,188.82 235.40,9.26"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="11.11" length="187.62" shape="225.95,383.13 167.98,204.69"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="11.11" length="221.97" shape="235.40,383.15 365.86,203.58"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="11.11" length="221.96" shape="220.38,390.75 9.28,322.16"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="11.11" length="187.61" shape="7.38,310.12 159.16,199.85"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="11.11" length="221.96" shape="10.27,319.12 221.37,387.71"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="11.11" length="221.96" shape="-1.60,307.18 -1.60,85.22"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="11.11" length="187.61" shape="9.26,79.69 161.04,189.97"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="11.11" length="221.96" shape="1.60,85.22 1.60,307.18"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="11.11" length="221.96" shape="9.28,70.24 220.38,1.65"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="11.11" length="187.61" shape="228.99,10.27 171.02,188.70"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="11.11" length="221.96" shape="237.99,7.38 368.45,186.94"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="11.11" length="221.96" shape="221.37,4.70 10.27,73.28"/>
    </edge>

    <tlLogic id="A1" type="actuated" programID="0" offset="0">
        <phase duration="32" state="GGGGrrrrrrrrrrrrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrrrrr"/>
        <phase duration="32" state="rrrrGGGGrrrrrrrrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrrrrrr"/>
        <phase duration="32" state="rrrrrrrrGGGGrrrrrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrrrrrr"/>
        <phase duration="32" state="rrrrrrrrrrrrGGGGrrrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyyrrrr"/>
        <phase duration="32" state="rrrrrrrrrrrrrrrrGGGG" minDur="5" maxDur="50"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrryyyy"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="166.90" y="196.20" incLanes="B2A1_0 B1A1_0 B5A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0" shape="166.45,205.18 172.54,203.20 172.30,201.09 172.61,200.35 173.22,199.82 174.12,199.51 175.30,199.40 175.30,193.00 173.22,192.58 172.61,192.05 172.30,191.31 172.27,190.36 172.54,189.20 166.45,187.22 165.41,189.07 164.72,189.48 163.92,189.55 163.00,189.28 161.98,188.67 158.22,193.85 159.66,195.42 159.84,196.20 159.66,196.98 159.12,197.77 158.22,198.55 161.98,203.73 163.92,202.85 164.72,202.92 165.41,203.33 165.99,204.08">
        <request index="0"  response="00000000010000000000" foes="00001000010000100000" cont="0"/>
        <request index="1"  response="00000000010000000000" foes="11111000110001100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="11100111110011100000" cont="0"/>
        <request index="3"  response="00000000001100000000" foes="11000110001111100000" cont="0"/>
        <request index="4"  response="00000100001000000000" foes="10000100001000000000" cont="0"/>
        <request index="5"  response="00000100011000001111" foes="10001100011000001111" cont="0"/>
        <request index="6"  response="01000000111000001110" foes="01111100111000001110" cont="0"/>
        <request index="7"  response="01100011111000001100" foes="01100011111000001100" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01000010000000001000" cont="0"/>
        <request index="9"  response="00000000000000000000" foes="11000110000011111000" cont="0"/>
        <request index="10" response="00000000000000000100" foes="11001110000011100111" cont="0"/>
        <request index="11" response="00000000000000000110" foes="00111110000011000110" cont="0"/>
        <request index="12" response="00000000000000000100" foes="00100000000010000100" cont="0"/>
        <request index="13" response="01000000111100001100" foes="01100000111110001100" cont="0"/>
        <request index="14" response="00000000111001001100" foes="11100000111001111100" cont="0"/>
        <request index="15" response="01000000110001100011" foes="11100000110001100011" cont="0"/>
        <request index="16" response="00000000100001000010" foes="00000000100001000010" cont="0"/>
        <request index="17" response="00001111100001000110" foes="00001111100011000110" cont="0"/>
        <request index="18" response="00000100011100001110" foes="00001110011111001110" cont="0"/>
        <request index="19" response="00001100011000111110" foes="00001100011000111110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="373.20" y="196.20" incLanes="B5B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_6_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0" shape="369.75,186.00 364.57,189.76 365.43,191.56 365.33,192.19 364.88,192.64 364.08,192.91 362.92,193.00 362.92,199.40 364.88,199.76 365.33,200.21 365.43,200.84 365.18,201.65 364.57,202.64 369.75,206.40 371.80,203.00 373.04,199.60 373.45,196.20 373.04,192.80 371.80,189.40">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="230.65" y="392.41" incLanes="B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_6_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0" shape="239.28,385.97 234.10,382.21 232.66,383.59 232.03,383.69 231.46,383.40 230.96,382.72 230.52,381.64 224.43,383.62 224.69,385.60 224.41,386.17 223.84,386.45 222.99,386.46 221.86,386.19 219.88,392.28 223.75,393.18 227.37,393.31 230.73,392.65 233.83,391.21 236.68,388.98">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="0.00" y="317.46" incLanes="B2B3_0 A1B3_0 B4B3_0" intLanes=":B3_0_0 :B3_6_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0" shape="8.79,323.68 10.77,317.59 9.01,316.65 8.72,316.08 8.82,315.45 9.31,314.76 10.20,314.01 6.44,308.83 4.64,309.69 4.01,309.59 3.56,309.14 3.29,308.34 3.20,307.18 -3.20,307.18 -2.87,311.14 -1.87,314.62 -0.20,317.61 2.13,320.12 5.12,322.14">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="0.00" y="74.94" incLanes="B3B4_0 A1B4_0 B5B4_0" intLanes=":B4_0_0 :B4_6_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0" shape="-3.20,85.22 3.20,85.22 3.56,83.26 4.01,82.81 4.64,82.71 5.45,82.96 6.44,83.57 10.20,78.39 8.82,76.95 8.72,76.32 9.01,75.75 9.69,75.25 10.77,74.81 8.79,68.72 5.13,70.26 2.13,72.28 -0.20,74.79 -1.87,77.78 -2.87,81.26">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="B5" type="priority" x="230.65" y="0.00" incLanes="B1B5_0 B4B5_0 A1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_6_0 :B5_4_0 :B5_5_0" shape="234.10,10.20 239.28,6.44 236.68,3.43 233.83,1.20 230.73,-0.24 227.37,-0.90 223.75,-0.77 219.88,0.13 221.86,6.22 223.84,5.96 224.41,6.24 224.69,6.81 224.70,7.66 224.43,8.79 230.52,10.77 231.46,9.01 232.03,8.72 232.66,8.82 233.35,9.31">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>

    <junction id=":B1_6_0" type="internal" x="371.02" y="194.43" incLanes=":B1_1_0 B2B1_0" intLanes=":B1_3_0 :B1_4_0 :B1_5_0"/>
    <junction id=":B2_6_0" type="internal" x="231.66" y="389.79" incLanes=":B2_1_0 B3B2_0" intLanes=":B2_3_0 :B2_4_0 :B2_5_0"/>
    <junction id=":B3_6_0" type="internal" x="2.80" y="317.61" incLanes=":B3_1_0 B4B3_0" intLanes=":B3_3_0 :B3_4_0 :B3_5_0"/>
    <junction id=":B4_6_0" type="internal" x="0.72" y="77.65" incLanes=":B4_1_0 B5B4_0" intLanes=":B4_3_0 :B4_4_0 :B4_5_0"/>
    <junction id=":B5_6_0" type="internal" x="228.29" y="1.52" incLanes=":B5_3_0 B1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_5_0"/>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_2_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_3_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_3_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_2_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3B4" fromLane="0" toLane="0" via=":B3_3_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_2_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4B5" fromLane="0" toLane="0" via=":B4_3_0" dir="l" state="m"/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_4_0" dir="r" state="m"/>
    <connection from="A1B5" to="B5B1" fromLane="0" toLane="0" via=":B5_5_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="R" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_6_0" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1" to="A1B5" fromLane="0" toLane="0" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="L" state="M"/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" dir="R" state="M"/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="R" state="o"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_5_0" dir="R" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_0_0" dir="L" state="M"/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_16_0" tl="A1" linkIndex="16" dir="r" state="o"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" tl="A1" linkIndex="17" dir="R" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" tl="A1" linkIndex="18" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_19_0" tl="A1" linkIndex="19" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="R" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_0_0" dir="L" state="M"/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="R" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_14_0" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_5_0" dir="R" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="0" toLane="0" via=":B5_2_0" dir="L" state="M"/>
    <connection from="B4B5" to="B5A1" fromLane="0" toLane="0" via=":B5_3_0" dir="l" state="m"/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="R" state="O"/>
    <connection from="B5A1" to="A1B3" fromLane="0" toLane="0" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="B5A1" to="A1B4" fromLane="0" toLane="0" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="L" state="M"/>
    <connection from="B5B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_5_0" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_6" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_10" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" via=":B1_6_0" dir="l" state="m"/>
    <connection from=":B1_6" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" via=":B2_6_0" dir="l" state="m"/>
    <connection from=":B2_6" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_4" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_0" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_1" to="B3A1" fromLane="0" toLane="0" via=":B3_6_0" dir="l" state="m"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_4" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_0" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_1" to="B4A1" fromLane="0" toLane="0" via=":B4_6_0" dir="l" state="m"/>
    <connection from=":B4_6" to="B4A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_2" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_3" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_4" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_2" to="B5B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_3" to="B5A1" fromLane="0" toLane="0" via=":B5_6_0" dir="l" state="m"/>
    <connection from=":B5_6" to="B5A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
