<?xml version="1.0" encoding="UTF-8" ?>
<!-- rsph compat test (tests/mdbc.rs): a 2D tank of still water, 0.6 m wide and 0.3 m deep at
     dp 0.01, with three-layer mDBC walls (Boundary 2, SlipMode 1). The wall surfaces are half
     a dp inside the outer boundary layer (x = 0.005, x = 0.595, z = 0.005); each boundary
     particle's normal runs from it to the nearest point of that surface (a corner point for the
     corner particles), given with <boundnormal_set>, which DualSPHysics v5.4 and rsph both
     apply at the start. The boundnormal_set list was written by a loop (bottom, left and right layers k = 0..2, corner particles i, j = 0..2). -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="0.7" y="0" z="0.5" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.02" y="-1" z="-0.02" />
                        <size x="0.64" y="2" z="0.02" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.02" y="-1" z="0.01" />
                        <size x="0.02" y="2" z="0.39" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.6" y="-1" z="0.01" />
                        <size x="0.02" y="2" z="0.39" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.01" y="-1" z="0.01" />
                        <size x="0.395" y="2" z="0.195" />
                    </drawbox>
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.405" y="-1" z="0.01" />
                        <size x="0.03" y="2" z="0.39" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" />
                <mvrectsinu id="1" duration="100" anglesunits="radians">
                    <freq x="1.5" y="0" z="0" />
                    <ampl x="0.02" y="0" z="0" />
                    <phase x="0" y="0" z="0" />
                </mvrectsinu>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <initialize>
            <boundnormal_set mkbound="0" comment="bottom, layer 0">
                <normal x="0.0000" y="0" z="0.0050" />
                <onlypos>
                    <posmin x="0.0050" y="-1" z="-0.0040" />
                    <posmax x="0.5950" y="1" z="0.0040" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left wall, layer 0">
                <normal x="0.0050" y="0" z="0.0000" />
                <onlypos>
                    <posmin x="-0.0040" y="-1" z="0.0050" />
                    <posmax x="0.0040" y="1" z="0.5000" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right wall, layer 0">
                <normal x="-0.0050" y="0" z="0.0000" />
                <onlypos>
                    <posmin x="0.5960" y="-1" z="0.0050" />
                    <posmax x="0.6040" y="1" z="0.5000" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="bottom, layer 1">
                <normal x="0.0000" y="0" z="0.0150" />
                <onlypos>
                    <posmin x="0.0050" y="-1" z="-0.0140" />
                    <posmax x="0.5950" y="1" z="-0.0060" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left wall, layer 1">
                <normal x="0.0150" y="0" z="0.0000" />
                <onlypos>
                    <posmin x="-0.0140" y="-1" z="0.0050" />
                    <posmax x="-0.0060" y="1" z="0.5000" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right wall, layer 1">
                <normal x="-0.0150" y="0" z="0.0000" />
                <onlypos>
                    <posmin x="0.6060" y="-1" z="0.0050" />
                    <posmax x="0.6140" y="1" z="0.5000" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="bottom, layer 2">
                <normal x="0.0000" y="0" z="0.0250" />
                <onlypos>
                    <posmin x="0.0050" y="-1" z="-0.0240" />
                    <posmax x="0.5950" y="1" z="-0.0160" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left wall, layer 2">
                <normal x="0.0250" y="0" z="0.0000" />
                <onlypos>
                    <posmin x="-0.0240" y="-1" z="0.0050" />
                    <posmax x="-0.0160" y="1" z="0.5000" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right wall, layer 2">
                <normal x="-0.0250" y="0" z="0.0000" />
                <onlypos>
                    <posmin x="0.6160" y="-1" z="0.0050" />
                    <posmax x="0.6240" y="1" z="0.5000" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 0,0">
                <normal x="0.0050" y="0" z="0.0050" />
                <onlypos>
                    <posmin x="-0.0040" y="-1" z="-0.0040" />
                    <posmax x="0.0040" y="1" z="0.0040" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 0,0">
                <normal x="-0.0050" y="0" z="0.0050" />
                <onlypos>
                    <posmin x="0.5960" y="-1" z="-0.0040" />
                    <posmax x="0.6040" y="1" z="0.0040" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 0,1">
                <normal x="0.0050" y="0" z="0.0150" />
                <onlypos>
                    <posmin x="-0.0040" y="-1" z="-0.0140" />
                    <posmax x="0.0040" y="1" z="-0.0060" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 0,1">
                <normal x="-0.0050" y="0" z="0.0150" />
                <onlypos>
                    <posmin x="0.5960" y="-1" z="-0.0140" />
                    <posmax x="0.6040" y="1" z="-0.0060" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 0,2">
                <normal x="0.0050" y="0" z="0.0250" />
                <onlypos>
                    <posmin x="-0.0040" y="-1" z="-0.0240" />
                    <posmax x="0.0040" y="1" z="-0.0160" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 0,2">
                <normal x="-0.0050" y="0" z="0.0250" />
                <onlypos>
                    <posmin x="0.5960" y="-1" z="-0.0240" />
                    <posmax x="0.6040" y="1" z="-0.0160" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 1,0">
                <normal x="0.0150" y="0" z="0.0050" />
                <onlypos>
                    <posmin x="-0.0140" y="-1" z="-0.0040" />
                    <posmax x="-0.0060" y="1" z="0.0040" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 1,0">
                <normal x="-0.0150" y="0" z="0.0050" />
                <onlypos>
                    <posmin x="0.6060" y="-1" z="-0.0040" />
                    <posmax x="0.6140" y="1" z="0.0040" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 1,1">
                <normal x="0.0150" y="0" z="0.0150" />
                <onlypos>
                    <posmin x="-0.0140" y="-1" z="-0.0140" />
                    <posmax x="-0.0060" y="1" z="-0.0060" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 1,1">
                <normal x="-0.0150" y="0" z="0.0150" />
                <onlypos>
                    <posmin x="0.6060" y="-1" z="-0.0140" />
                    <posmax x="0.6140" y="1" z="-0.0060" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 1,2">
                <normal x="0.0150" y="0" z="0.0250" />
                <onlypos>
                    <posmin x="-0.0140" y="-1" z="-0.0240" />
                    <posmax x="-0.0060" y="1" z="-0.0160" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 1,2">
                <normal x="-0.0150" y="0" z="0.0250" />
                <onlypos>
                    <posmin x="0.6060" y="-1" z="-0.0240" />
                    <posmax x="0.6140" y="1" z="-0.0160" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 2,0">
                <normal x="0.0250" y="0" z="0.0050" />
                <onlypos>
                    <posmin x="-0.0240" y="-1" z="-0.0040" />
                    <posmax x="-0.0160" y="1" z="0.0040" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 2,0">
                <normal x="-0.0250" y="0" z="0.0050" />
                <onlypos>
                    <posmin x="0.6160" y="-1" z="-0.0040" />
                    <posmax x="0.6240" y="1" z="0.0040" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 2,1">
                <normal x="0.0250" y="0" z="0.0150" />
                <onlypos>
                    <posmin x="-0.0240" y="-1" z="-0.0140" />
                    <posmax x="-0.0160" y="1" z="-0.0060" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 2,1">
                <normal x="-0.0250" y="0" z="0.0150" />
                <onlypos>
                    <posmin x="0.6160" y="-1" z="-0.0140" />
                    <posmax x="0.6240" y="1" z="-0.0060" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="left corner 2,2">
                <normal x="0.0250" y="0" z="0.0250" />
                <onlypos>
                    <posmin x="-0.0240" y="-1" z="-0.0240" />
                    <posmax x="-0.0160" y="1" z="-0.0160" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="0" comment="right corner 2,2">
                <normal x="-0.0250" y="0" z="0.0250" />
                <onlypos>
                    <posmin x="0.6160" y="-1" z="-0.0240" />
                    <posmax x="0.6240" y="1" z="-0.0160" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="10" comment="paddle, layer 0">
                <normal x="-0.0050" y="0" z="0" />
                <onlypos>
                    <posmin x="0.4060" y="-1" z="0.005" />
                    <posmax x="0.4140" y="1" z="0.5" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="10" comment="paddle, layer 1">
                <normal x="-0.0150" y="0" z="0" />
                <onlypos>
                    <posmin x="0.4160" y="-1" z="0.005" />
                    <posmax x="0.4240" y="1" z="0.5" />
                </onlypos>
            </boundnormal_set>
            <boundnormal_set mkbound="10" comment="paddle, layer 2">
                <normal x="-0.0250" y="0" z="0" />
                <onlypos>
                    <posmin x="0.4260" y="-1" z="0.005" />
                    <posmax x="0.4340" y="1" z="0.5" />
                </onlypos>
            </boundnormal_set>
            </initialize>
        </special>
        <parameters>
            <parameter key="Boundary" value="2" comment="1:DBC, 2:mDBC" />
            <parameter key="SlipMode" value="2" />
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="1.0" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
