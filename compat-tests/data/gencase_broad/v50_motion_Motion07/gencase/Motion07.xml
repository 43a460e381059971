<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:01">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.01">
                <pointmin x="-2" y="-1" z="0" />
                <pointmax x="2" y="1" z="3.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="face" />
                    <setmkbound mk="0" />
                    <drawbox rem="Axis">
                        <boxfill>all</boxfill>
                        <point x="-1.5" y="-1.2" z="-0.01" />
                        <size x="3" y="2" z="0.01" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawprism rem="Base">
                        <point x="-0.2" y="-0.2" z="0" />
                        <point x="0.2" y="-0.2" z="0" />
                        <point x="0.2" y="0.2" z="0" />
                        <point x="-0.2" y="0.2" z="0" />
                        <point x="-0.1" y="-0.1" z="3" />
                        <point x="0.1" y="-0.1" z="3" />
                        <point x="0.1" y="0.1" z="3" />
                        <point x="-0.1" y="0.1" z="3" />
                    </drawprism>
                    <setmkbound mk="2" />
                    <drawbox rem="Axis">
                        <boxfill>all</boxfill>
                        <point x="-0.05" y="0" z="2.8" />
                        <size x="0.1" y="-0.7" z="0.1" />
                    </drawbox>
                    <setmkbound mk="4" />
                    <drawbox rem="Blade">
                        <boxfill>all</boxfill>
                        <point x="-0.1" y="-0.65" z="0.2" />
                        <size x="0.2" y="0.1" z="2.75" />
                    </drawbox>
                    <setmkbound mk="5" />
                    <drawbox rem="Block">
                        <boxfill>all</boxfill>
                        <point x="-0.35" y="-0.7" z="0.1" />
                        <size x="0.7" y="0.05" z="0.4" />
                    </drawbox>
                    <setmkbound mk="6" />
                    <drawbox rem="Shadow">
                        <boxfill>all</boxfill>
                        <point x="-0.35" y="-0.75" z="0" />
                        <size x="0.7" y="0.15" z="0.02" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="4">
                <begin mov="1" start="0" />
                <mvrotsinu id="1" duration="5" next="2" anglesunits="degrees">
                    <freq v="0.2" units_comment="1/s" />
                    <ampl v="60" units_comment="degrees" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvrotsinu>
                <mvrotsinu id="2" duration="5" next="1" anglesunits="degrees">
                    <freq v="0.4" units_comment="1/s" />
                    <ampl v="75" units_comment="degrees" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvrotsinu>
            </objreal>
            <objreal ref="5">
                <begin mov="1" start="0" />
                <mvcirsinu id="1" duration="5" next="2" anglesunits="degrees">
                    <freq v="0.2" units_comment="1/s" />
                    <ampl v="60" units_comment="degrees" />
                    <phase v="0" units_comment="degrees" />
                    <ref x="0" y="-0.7" z="0.2" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvcirsinu>
                <mvcirsinu id="2" duration="5" next="1" anglesunits="degrees">
                    <freq v="0.4" units_comment="1/s" />
                    <ampl v="75" units_comment="degrees" />
                    <phase v="0" units_comment="degrees" />
                    <ref x="0" y="-0.7" z="0.2" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvcirsinu>
            </objreal>
            <objreal ref="6">
                <begin mov="1" start="0" />
                <mvrectsinu id="1" duration="5" next="2" anglesunits="degrees">
                    <freq x="0.2" y="0" z="0" units_comment="1/s" />
                    <ampl x="2.3" y="0" z="0" units_comment="metres (m)" />
                    <phase x="0" y="0" z="0" units_comment="degrees" />
                </mvrectsinu>
                <mvrectsinu id="2" duration="5" next="1" anglesunits="degrees">
                    <freq x="0.4" y="0" z="0" units_comment="1/s" />
                    <ampl x="2.55" y="0" z="0" units_comment="metres (m)" />
                    <phase x="0" y="0" z="0" units_comment="degrees" />
                </mvrectsinu>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="20" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="126329" nb="126329" nbf="100934" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-1.5" y="-1" z="0" />
                    <posmax x="1.5" y="0.8" z="3" />
                </positions>
                <fixed count="100934" id="0-100933" mkcount="3" mkvalues="10-12" />
                <moving count="25395" id="100934-126328" mkcount="3" mkvalues="14-16" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="51664" />
            <fixed mkbound="1" mk="11" begin="51664" count="46348" />
            <fixed mkbound="2" mk="12" begin="98012" count="2922" />
            <moving mkbound="4" mk="14" begin="100934" count="16251" refmotion="0" />
            <moving mkbound="5" mk="15" begin="117185" count="6702" refmotion="1" />
            <moving mkbound="6" mk="16" begin="123887" count="2442" refmotion="2" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.01" units_comment="metres (m)" />
            <h value="0.017320508076" units_comment="metres (m)" />
            <b value="0" units_comment="Pascal (Pa)" />
            <massbound value="0.001" units_comment="kg" />
            <massfluid value="0.001" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrotsinu id="1" duration="5" next="2" anglesunits="degrees">
                    <freq v="0.2" units_comment="1/s" />
                    <ampl v="60" units_comment="degrees" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvrotsinu>
                <mvrotsinu id="2" duration="5" next="1" anglesunits="degrees">
                    <freq v="0.4" units_comment="1/s" />
                    <ampl v="75" units_comment="degrees" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvrotsinu>
            </objreal>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvcirsinu id="1" duration="5" next="2" anglesunits="degrees">
                    <freq v="0.2" units_comment="1/s" />
                    <ampl v="60" units_comment="degrees" />
                    <phase v="0" units_comment="degrees" />
                    <ref x="0" y="-0.7" z="0.2" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvcirsinu>
                <mvcirsinu id="2" duration="5" next="1" anglesunits="degrees">
                    <freq v="0.4" units_comment="1/s" />
                    <ampl v="75" units_comment="degrees" />
                    <phase v="0" units_comment="degrees" />
                    <ref x="0" y="-0.7" z="0.2" />
                    <axisp1 x="0" y="0" z="2.85" />
                    <axisp2 x="0" y="1" z="2.85" />
                </mvcirsinu>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0" />
                <mvrectsinu id="1" duration="5" next="2" anglesunits="degrees">
                    <freq x="0.2" y="0" z="0" units_comment="1/s" />
                    <ampl x="2.3" y="0" z="0" units_comment="metres (m)" />
                    <phase x="0" y="0" z="0" units_comment="degrees" />
                </mvrectsinu>
                <mvrectsinu id="2" duration="5" next="1" anglesunits="degrees">
                    <freq x="0.4" y="0" z="0" units_comment="1/s" />
                    <ampl x="2.55" y="0" z="0" units_comment="metres (m)" />
                    <phase x="0" y="0" z="0" units_comment="degrees" />
                </mvrectsinu>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="Motion07__Actual.vtk" mk="10-12,14-16" mkbound="0-2,4-6" />
        </vtkout>
    </execution>
</case>
