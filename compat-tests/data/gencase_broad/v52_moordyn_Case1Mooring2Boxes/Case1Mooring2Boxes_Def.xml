<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 v4.0.077 (14-08-2018)" date="14-08-2018 17:58:34">
    <casedef>
        <constantsdef>            
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="3" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Politropic constant for water used in the state equation" />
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
            <definition dp="0.01" units_comment="metres (m)">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-1.5" y="0" z="-2" />
                <pointmax x="1.5" y="0" z="1.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Fluid mk=0 -->
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-1" y="-2" z="-1.5" />
                        <size x="2" y="4" z="1.5" />
                    </drawbox>
                    <!-- Tank mk=0 -->
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all ^ top</boxfill>
                        <point x="-1" y="-2" z="-1.5" />
                        <size x="2" y="4" z="2" />
                    </drawbox>
                    <setmkbound mk="45" />
                    <drawbox>
                    <!-- Box with moorings mk=45 -->
                        <boxfill>solid</boxfill>
                        <point x="0.5" y="-2" z="-1" />
                        <size x="0.2" y="4" z="0.2" />
                    </drawbox>
                    <!-- Box with moorings mk=50 -->
                    <setmkbound mk="50" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.7" y="-2" z="-1" />
                        <size x="0.2" y="4" z="0.2" />
                    </drawbox>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="45" relativeweight="0.5" />
            <floating mkbound="50" relativeweight="1.5" />
        </floatings>
    </casedef>
    <execution>
        <special>
            <moorings>
                <savevtk_moorings value="false" comment="Saves vtk with moorings (default=true)" />
                <savevtk_lines value="true" comment="Saves vtk with mooring lines (default=true)" />
                <savecsv_points value="true" comment="Saves csv with link points (default=true)" />
                <savevtk_points value="false" comment="Saves vtk with link points (default=false)" />
                <mooredfloatings>
                    <floating mkbound="45" comment="Mkbound of the Floating body the mooring is linked to" />
                    <floating mkbound="50" comment="Mkbound of the Floating body the mooring is linked to" />
                </mooredfloatings>
            <!-- <moordyn file="moordyn.xml" />  % Loads the configuration of the file indicates in attrtibute "file"  -->
            <moordyn comment="MoorDyn configuration"> %Loads the next configuration
                <solverOptions>
                        <waterDepth value="1.5" comment="Water depth" units_comment="m"/>
						<freesurface value="0" comment="Z position of the water free surface.(default=0)" />
                        <kBot value="3.0e6" comment="Bottom stiffness constant. (default=3.0e6)" units_comment="Pa/m"/>
                        <cBot value="3.0e5" comment="Bottom damping constant. (default=3.0e5)"  units_comment="Pa*s/m" />
                        <dtM value="0.0002" comment="Desired mooring model time step. (default=0.0001)"/> 
                        <waveKin value="0" comment="Wave kinematics flag ( 0: neglect [the only option currently supported] ). (default=0)"/>
                        <writeUnits value="yes" comment="Write units line. value=[yes|no]. (default=yes)"/>
                        <frictionCoefficient value="0" comment="General bottom friction coefficient, as a start. (default=0.0)"/>
                        <fricDamp value="200" comment="Damping coefficient used to model the friction with speeds near zero. (default=200.0)"/>
                        <statDynFricScale value="1.0" comment="Ratio between static and dynamic friction (mu_static/mu_dynamic). (default=1.0)"/>
                        <dtIC value="1.0" comment="Period to analyse convergence of dynamic relaxation for initial conditions. (default=1.0)" units_comment="s"/>
                        <cdScaleIC value="2" comment="Factor by which to scale drag coefficients during dynamic relaxation IC generation. (default=5)"/>    
                        <threshIC value="0.001" comment="Convergence threshold for for initial conditions. (default=0.001)"/>
                        <tmaxIC value="2" comment="Maximum time for initial conditions without convergence.(default=0)" units_comment="s"/>
                    </solverOptions>
                    <bodies>
                        <body ref="45" comment="Floating driven structure to attach mooring lines."/>
                        <body ref="50" comment="Floating driven structure to attach mooring lines."/>
                    </bodies>
                    <lines>
                        <linedefault comment="Shared properties for each line.">
                            <ea value="2.9e3" comment="Line stiffness, product of elasticity modulus and cross-sectional area." units_comment="N"/>
                            <diameter value="3.656e-3" comment="Volume-equivalent diameter of the line." units_comment="m"/>
                            <massDenInAir value="0.0607" comment="Mass per unit length of the line." units_comment="kg/m"/>
                            <ba value="-0.8" comment="Line internal damping (BA/-zeta). (default=-0.8)" units_comment="Ns"/>
                            <can value="1.0" comment="Transverse added mass coefficient (with respect to line displacement). (default=1.0)"/>      
                            <cat value="0.0" comment="Tangential added mass coefficient (with respect to line displacement). (default=0.0)"/>   
                            <cdn value="1.6" comment="Transverse drag coefficient (with respect to frontal area, d*l). (default=1.6)"/>    
                            <cdt value="0.05" comment="Tangential drag coefficient (with respect to surface area, π*d*l). (default=0.05)"/>  
                            <outputFlags value="p" comment="Node output properties.(default=-) " />
                        </linedefault>
                        <line>  %line 0
                            <vesselconnection bodyref="50" x="-0.5" y="0.0" z="-1.0" />
                            <vesselconnection bodyref="45" x="0.5" y="0.0" z="-1.0" />
                            <length value="1" comment="Unstretched length." units_comment="(m)"/>
                            <segments value="20" />
                        </line>
                    </lines>
                    <savedata comment="Saves CSV with the connection properties." >
                        <tension value="true" comment="Stores tensions at the connections.(default: value=false)"/>
                        <force value="true" comment="Stores forces at the connections.(default: value=false)"/>
                        <velocity value="true" comment="Stores velocities at the connections.(default: value=false)"/>
                        <position value="true" comment="Stores positions at the connections.(default: value=false)"/>
                    </savedata>
                </moordyn>                        
            </moorings>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="1" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="2" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="Allowed %/100 of fluid particles out the domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 20%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
